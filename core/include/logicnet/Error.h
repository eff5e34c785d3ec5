#pragma once
#include <stdexcept>
#include <string>

namespace inet {

/// Base of every error LogicNet throws. The message is meant for a configurator: it names
/// the file, block, port or parameter and says what is allowed.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An invalid parameter name or value: "threshold.value: 300 is outside [0, 255]".
class ParamError : public Error {
 public:
  using Error::Error;
};

/// A .inet file that cannot be read: "nets/a.inet:12: unknown attribute 'frm' in <link>".
class LoadError : public Error {
 public:
  using Error::Error;
};

}  // namespace inet
