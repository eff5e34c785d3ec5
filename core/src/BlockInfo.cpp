#include "logicnet/BlockInfo.h"

#include <cctype>

namespace inet {

BlockInfo&& BlockInfo::in(std::string n, std::string typeId, std::string doc, bool optional) && {
  inputs.push_back({std::move(n), std::move(typeId), std::move(doc), optional});
  return std::move(*this);
}

BlockInfo&& BlockInfo::out(std::string n, std::string typeId, std::string doc) && {
  outputs.push_back({std::move(n), std::move(typeId), std::move(doc), false});
  return std::move(*this);
}

BlockInfo&& BlockInfo::param(ParamSpec spec) && {
  params.push_back(std::move(spec));
  return std::move(*this);
}

std::string BlockInfo::category() const {
  auto p = type.rfind('/');
  return p == std::string::npos ? std::string() : type.substr(0, p);
}

std::string BlockInfo::name() const {
  auto p = type.rfind('/');
  return p == std::string::npos ? type : type.substr(p + 1);
}

std::string BlockInfo::referenceAnchor() const {
  std::string a;
  for (char c : type)
    a += std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : '-';
  return a;
}

const ParamSpec* BlockInfo::findParam(std::string_view n) const {
  for (const auto& p : params)
    if (p.name == n) return &p;
  return nullptr;
}

}  // namespace inet
