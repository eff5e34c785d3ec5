#pragma once
#include <fstream>
#include <string>
#include <vector>

#include "logicnet/Block.h"

namespace inet::io {

/// IO/WriteCSV: one row of numbers per pass (per video frame), or a whole matrix, to a CSV file.
class WriteCsv : public Block {
 public:
  static BlockInfo describe();
  WriteCsv();
  const std::vector<PortSpec>& inputs() const override { return inputs_; }
  void process(ProcessContext& ctx) override;
  void reset() override;
  void validate(std::vector<std::string>& problems) const override;

 protected:
  void paramChanged(std::string_view name) override;

 private:
  void rebuild(std::vector<std::string> columns);
  std::vector<PortSpec> inputs_;
  std::vector<std::string> columns_;
  std::string columnsError_;  // why the 'columns' text cannot be used, or ""
  std::ofstream file_;
  std::string openPath_;
  long rows_ = 0;
};

}  // namespace inet::io
