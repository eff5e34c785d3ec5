#pragma once
// Parameter descriptions and values.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace inet {

enum class ParamKind { Int, Double, Bool, Enum, String, Path };

/// A parameter value. Enum parameters hold the name of their choice.
using ParamValue = std::variant<std::int64_t, double, bool, std::string>;

const char* toString(ParamKind kind);

/// The static description of one parameter: type, default, hard range, step, choices, docs.
///
///   ParamSpec::integer("value", 128, 0, 255).withDoc("Threshold level")
struct ParamSpec {
  std::string name;
  ParamKind kind = ParamKind::Int;
  ParamValue defaultValue = std::int64_t{0};
  double min = 0, max = 0, step = 1;  ///< hard range and step of Int and Double parameters
  std::vector<std::string> choices;   ///< Enum choices, in order
  std::vector<std::string> choiceDocs;
  std::string doc;
  std::string fileFilter;  ///< Path: a file-dialog filter such as "Images (*.png *.jpg)"

  static ParamSpec integer(std::string name, std::int64_t def, std::int64_t min, std::int64_t max,
                           std::int64_t step = 1);
  static ParamSpec real(std::string name, double def, double min, double max, double step = 0.1);
  static ParamSpec boolean(std::string name, bool def);
  static ParamSpec choice(std::string name, std::vector<std::string> choices,
                          std::string def = {});
  static ParamSpec text(std::string name, std::string def = {});
  static ParamSpec path(std::string name, std::string def = {}, std::string filter = {});
  ParamSpec&& withDoc(std::string d) && { doc = std::move(d); return std::move(*this); }
  ParamSpec&& withChoiceDocs(std::vector<std::string> d) && { choiceDocs = std::move(d); return std::move(*this); }

  bool isNumeric() const { return kind == ParamKind::Int || kind == ParamKind::Double; }

  /// Checks `v` against type and range. Returns an empty string when valid, otherwise the
  /// reason, e.g. "300 is outside [0, 255]".
  std::string check(const ParamValue& v) const;
  /// Parses text (as in .inet files and --set) into a value of this kind. On failure returns
  /// nullopt and sets `error` ("'abc' is not an integer").
  std::optional<ParamValue> parse(std::string_view text, std::string& error) const;
  /// Converts a number into this parameter's kind (Int rounds, Bool is x != 0).
  ParamValue fromNumber(double x) const;
  /// The allowed values in words: "[0, 255]", "one of binary, binary_inv", "true or false".
  std::string rangeText() const;
};

/// Canonical text of a value (shortest round-trip form for doubles).
std::string formatParam(const ParamValue& v);
/// Numeric view: Int, Double and Bool values; Enum values are not numeric.
std::optional<double> paramAsNumber(const ParamValue& v);

}  // namespace inet
