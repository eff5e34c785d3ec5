#include "TableBlocks.h"

#include <cmath>
#include <iomanip>
#include <opencv2/core.hpp>
#include <sstream>

#include "logicnet/Checks.h"
#include "logicnet/Net.h"
#include "logicnet/Payloads.h"

namespace inet::io {

namespace {
std::string cell(double v) {
  if (std::isnan(v)) return "nan";
  std::ostringstream o;
  o << std::setprecision(10) << v;
  return o.str();
}
}  // namespace

BlockInfo WriteCsv::describe() {
  return BlockInfo("IO/WriteCSV",
                   "Writes numbers to a CSV file a spreadsheet or a plotting tool reads: one row per pass (per video "
                   "frame) with a column for each input, named by 'columns', after a header line. The file is "
                   "started afresh when the net starts over. A matrix input (a feedback loop's history, say) is "
                   "written whole instead, one row per matrix row, every pass replacing the file.")
      .in(kMatrix, type::Matrix, "Optional: a matrix written whole (rows x columns) in place of the per-pass row", true)
      .repeatedIn(kColumns, type::Double, "Column '{}': a number for each pass", "columns", true)
      .out(kRows, type::Int, "Data rows in the file so far")
      .param(ParamSpec::path("path", "../out/values.csv", "CSV files (*.csv)")
                 .withDoc("The file to write; relative paths are relative to the folder of the net; missing folders "
                          "are created"))
      .param(ParamSpec::text("columns", "value")
                 .withDoc("Comma-separated column names; each becomes a numeric input of the same name"))
      .param(ParamSpec::boolean("pass-column", true)
                 .withDoc("Start each row with the pass (frame) number, in a column named 'pass'"));
}

void WriteCsv::paramChanged(std::string_view name) {
  if (name == "path" || name == "columns" || name == "pass-column") reset();
}

std::vector<std::string> WriteCsv::columns() const {
  std::vector<std::string> names;
  const int start = groupStart(kColumns.order);
  for (int k = 0; k < groupCount(kColumns.order); ++k) names.push_back(inputs()[static_cast<std::size_t>(start + k)].name);
  return names;
}

void WriteCsv::validate(std::vector<std::string>& problems) const {
  if (portsProblem().empty() && groupCount(kColumns.order) == 0) problems.push_back("parameter 'columns' names no column");
}

void WriteCsv::reset() {
  file_.close();
  openPath_.clear();
  rows_ = 0;
}

void WriteCsv::process(ProcessContext& ctx) {
  if (!portsProblem().empty()) throw Error(portsProblem());
  const std::vector<std::string> names = columns();
  if (names.empty()) throw Error("parameter 'columns' names no column");
  std::string path = resolvePath(baseDir(), param<std::string>("path"));
  if (path.empty()) throw Error("parameter 'path' is empty");
  auto open = [&](bool truncate) {
    file_.close();
    file_.clear();
    file_.open(resolveOutputPath(baseDir(), param<std::string>("path")), truncate ? std::ios::trunc : std::ios::app);
    if (!file_) throw Error("cannot write '" + path + "' (is the folder writable?)");
    openPath_ = path;
  };
  bool passColumn = param<bool>("pass-column");

  if (ctx.has(kMatrix)) {  // a whole matrix, rewritten every pass
    cv::Mat d;
    matrixInput(ctx, kMatrix).convertTo(d, CV_64F);
    if (d.cols != 0 && static_cast<std::size_t>(d.cols) != names.size())
      throw Error("input 'matrix' has " + std::to_string(d.cols) + " column(s) but parameter 'columns' names " +
                  std::to_string(names.size()));
    open(true);
    for (std::size_t c = 0; c < names.size(); ++c) file_ << (c ? "," : "") << names[c];
    file_ << '\n';
    for (int r = 0; r < d.rows; ++r) {
      for (int c = 0; c < d.cols; ++c) file_ << (c ? "," : "") << cell(d.at<double>(r, c));
      file_ << '\n';
    }
    file_.close();  // the next pass writes the file anew
    openPath_.clear();
    if (file_.fail()) throw Error("cannot write '" + path + "' (disk full?)");
    rows_ = d.rows;
    ctx.out(kRows, static_cast<std::int64_t>(d.rows));
    return;
  }

  if (!file_.is_open() || openPath_ != path) {
    open(true);
    if (passColumn) file_ << "pass,";
    for (std::size_t c = 0; c < names.size(); ++c) file_ << (c ? "," : "") << names[c];
    file_ << '\n';
    rows_ = 0;
  }
  if (passColumn) file_ << ctx.pass() << ',';
  for (int c = 0; c < ctx.count(kColumns); ++c) {
    double v = std::nan("");
    if (ctx.has(kColumns[c])) v = ctx.number(kColumns[c]);
    file_ << (c ? "," : "") << cell(v);
  }
  file_ << '\n';
  file_.flush();
  if (!file_) throw Error("cannot write '" + path + "' (disk full?)");
  ctx.out(kRows, static_cast<std::int64_t>(++rows_));
}

}  // namespace inet::io
