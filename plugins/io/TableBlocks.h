#pragma once
#include <fstream>
#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::io {

/// IO/WriteCSV: one row of numbers per pass (per video frame), or a whole matrix, to a CSV file.
class WriteCsv : public Block {
  static constexpr In kMatrix{0, "matrix"};
  static constexpr InGroup kColumns{0, "column"};
  static constexpr Out kRows{0, "rows"};

 public:
  static BlockInfo describe();
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  std::vector<std::string> columns() const;  // the names of the column inputs
  std::ofstream file_;
  std::string openPath_;
  long rows_ = 0;
};

}  // namespace inet::io
