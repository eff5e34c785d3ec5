#include "TableBlocks.h"

#include <cmath>
#include <iomanip>
#include <opencv2/core.hpp>
#include <sstream>

#include "logicnet/Net.h"
#include "logicnet/Payloads.h"

namespace inet::io {

namespace {
PortSpec matrixPort() {
  return {"matrix", type::Matrix, "Optional: a matrix written whole (rows x columns) in place of the per-pass row", true};
}

// "a, b ,c" -> {"a", "b", "c"}; throws for an empty or invalid name.
std::vector<std::string> parseColumns(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    auto b = item.find_first_not_of(" \t"), e = item.find_last_not_of(" \t");
    std::string name = b == std::string::npos ? "" : item.substr(b, e - b + 1);
    if (!isValidBlockName(name))
      throw Error("parameter 'columns': '" + name + "' is not a column name (letters, digits, '_' and '-')");
    for (const auto& o : out)
      if (o == name) throw Error("parameter 'columns': column '" + name + "' is named twice");
    out.push_back(name);
  }
  if (out.empty()) throw Error("parameter 'columns' names no column");
  return out;
}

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
      .in(matrixPort().name, matrixPort().type, matrixPort().doc, true)
      .out("rows", type::Int, "Data rows in the file so far")
      .param(ParamSpec::path("path", "../out/values.csv", "CSV files (*.csv)")
                 .withDoc("The file to write; relative paths are relative to the folder of the net; missing folders "
                          "are created"))
      .param(ParamSpec::text("columns", "value")
                 .withDoc("Comma-separated column names; each becomes a numeric input of the same name"))
      .param(ParamSpec::boolean("pass-column", true)
                 .withDoc("Start each row with the pass (frame) number, in a column named 'pass'"));
}

WriteCsv::WriteCsv() { rebuild({"value"}); }

void WriteCsv::rebuild(std::vector<std::string> columns) {
  columns_ = std::move(columns);
  inputs_.assign(1, matrixPort());
  for (const auto& c : columns_) inputs_.push_back({c, type::Double, "Column '" + c + "': a number for each pass", true});
}

void WriteCsv::paramChanged(std::string_view name) {
  if (name == "columns") {
    try {
      rebuild(parseColumns(param<std::string>("columns")));
      columnsError_.clear();
      refreshInstance();
    } catch (const Error& e) {
      columnsError_ = e.what();  // the ports stay as they were; validate() and process() say why
    }
  }
  if (name == "path" || name == "columns" || name == "pass-column") reset();
}

void WriteCsv::validate(std::vector<std::string>& problems) const {
  if (!columnsError_.empty()) problems.push_back(columnsError_);
}

void WriteCsv::reset() {
  file_.close();
  openPath_.clear();
  rows_ = 0;
}

void WriteCsv::process(ProcessContext& ctx) {
  if (!columnsError_.empty()) throw Error(columnsError_);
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

  if (ctx.has(0)) {  // a whole matrix, rewritten every pass
    const cv::Mat& m = ctx.in<cv::Mat>(0);
    if (m.dims > 2 || m.channels() != 1)
      throw Error("input 'matrix' must be a single-channel 2-D matrix, got " + cv::typeToString(m.type()));
    cv::Mat d;
    m.convertTo(d, CV_64F);
    if (d.cols != 0 && static_cast<std::size_t>(d.cols) != columns_.size())
      throw Error("input 'matrix' has " + std::to_string(d.cols) + " column(s) but parameter 'columns' names " +
                  std::to_string(columns_.size()));
    open(true);
    for (std::size_t c = 0; c < columns_.size(); ++c) file_ << (c ? "," : "") << columns_[c];
    file_ << '\n';
    for (int r = 0; r < d.rows; ++r) {
      for (int c = 0; c < d.cols; ++c) file_ << (c ? "," : "") << cell(d.at<double>(r, c));
      file_ << '\n';
    }
    file_.close();  // the next pass writes the file anew
    openPath_.clear();
    if (file_.fail()) throw Error("cannot write '" + path + "' (disk full?)");
    rows_ = d.rows;
    ctx.out(0, static_cast<std::int64_t>(d.rows));
    return;
  }

  if (!file_.is_open() || openPath_ != path) {
    open(true);
    if (passColumn) file_ << "pass,";
    for (std::size_t c = 0; c < columns_.size(); ++c) file_ << (c ? "," : "") << columns_[c];
    file_ << '\n';
    rows_ = 0;
  }
  if (passColumn) file_ << ctx.pass() << ',';
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    double v = std::nan("");
    if (ctx.has(static_cast<int>(c) + 1)) v = ctx.number(static_cast<int>(c) + 1);
    file_ << (c ? "," : "") << cell(v);
  }
  file_ << '\n';
  file_.flush();
  if (!file_) throw Error("cannot write '" + path + "' (disk full?)");
  ctx.out(0, static_cast<std::int64_t>(++rows_));
}

}  // namespace inet::io
