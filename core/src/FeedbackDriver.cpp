#include "FeedbackDriver.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>

#include "BlockAccess.h"
#include "FeedbackController.h"
#include "Scheduler.h"

namespace inet {

namespace {

std::size_t at(int n) { return static_cast<std::size_t>(n); }

// Why a feedback loop's pass gave no criterion, or "" when it gave one: the feedback block or
// the evaluator did not run, because of the first block of the loop that failed (its message).
// Two status reads per iteration; the loop's blocks are looked at only when one of them is bad.
std::string loopFailure(const RunData& run, const Plan::Rule& r) {
  const bool blockBad = isBad(run.node(r.node).status);
  const int evaluator = r.criterion.node;
  const bool evaluatorBad = evaluator >= 0 && isBad(run.node(evaluator).status);
  if (!blockBad && !evaluatorBad) return {};
  for (int n : r.closure)
    if (run.node(n).status == BlockStatus::Failed) return run.node(n).error;
  if (blockBad) return "the feedback block did not run";
  return "the evaluator '" + run.plan->node(evaluator).block->name() + "' did not run";
}

// The loop's history output: a table of one row per iteration, the parameters' values, then the
// criterion (NaN when the evaluator gave none), plotted under the table in the Designer.
Value historyTable(const FeedbackResult& result, const FeedbackRule& rule) {
  Table t;
  for (const FeedbackParam& p : rule.params) t.columns.push_back(p.name);
  t.columns.push_back("criterion");
  t.firstRow = 1;
  t.plotColumn = static_cast<int>(rule.params.size());
  t.rows.reserve(result.history.size());
  for (const auto& step : result.history) {
    std::vector<double> row(step.params.begin(), step.params.end());
    row.resize(rule.params.size(), std::nan(""));
    row.push_back(step.valid ? step.criterion : std::nan(""));
    t.rows.push_back(std::move(row));
  }
  return Value::make<Table>(type::Table, std::move(t));
}

void setParam(const RunData& run, const Plan::Rule& r, std::size_t k, double value) {
  BlockAccess::setParam(*run.plan->node(r.paramNode[k]).block, r.paramIdx[k], r.specs[k]->fromNumber(value));
}

}  // namespace

struct FeedbackDriver::Loop {
  int rule = -1;  // index in the plan's rules; -1 once reported
  std::unique_ptr<FeedbackController> ctl;
  bool evaluating = true;  // the blocks ran with the values last proposed; their criterion is due
};

void FeedbackDriver::prepare(RunData& run) {
  const Plan& p = *run.plan;
  for (std::size_t i = 0; i < p.rules.size(); ++i) {
    const Plan::Rule& r = p.rules[i];
    if (!run.need[at(r.node)]) continue;
    if (r.historyConsumed) run.history[i] = historyTable(FeedbackResult{}, r.rule);
    for (std::size_t k = 0; k < r.rule.params.size(); ++k)
      if (r.rule.params[k].initial) setParam(run, r, k, *r.rule.params[k].initial);
  }
}

FeedbackDriver::FeedbackDriver(RunData& run, WorkerArena* arena, Clock::time_point start)
    : run_(run), arena_(arena), start_(start) {}

void FeedbackDriver::publishHistory(int rule, const FeedbackResult& result) {
  run_.history[at(rule)] = historyTable(result, run_.plan->rules[at(rule)].rule);
}

// The criterion of the last values: recorded, or the loop ends (cancelled, a block failed).
void FeedbackDriver::evaluate(Loop& a) {
  const Plan::Rule& r = run_.plan->rules[at(a.rule)];
  if (run_.context.cancel->load()) {
    a.ctl->abort(FeedbackOutcome::Cancelled, "the run was cancelled");
    return;
  }
  if (const std::string why = loopFailure(run_, r); !why.empty()) {
    a.ctl->observe(std::nullopt);
    const std::string when = a.ctl->iterations() == 0 ? std::string("in the first pass")
                                                      : "in iteration " + std::to_string(a.ctl->iterations());
    a.ctl->abort(FeedbackOutcome::Failed, when + ": " + why);
    return;
  }
  std::optional<double> c;
  double d = 0;
  if (const Value* v = run_.slot(r.criterion); v && v->toDouble(d)) c = d;
  a.ctl->observe(c);
  if (r.historyConsumed) publishHistory(a.rule, a.ctl->result());  // the loop's own plots see it grow
  if (run_.observer)
    run_.observer->feedbackIteration(*run_.plan->node(r.node).block, a.ctl->iterations(),
                                     a.ctl->result().history.back().params, c.value_or(0.0));
}

// Sets the next values; true when the loop's blocks must run with them.
bool FeedbackDriver::propose(Loop& a) {
  const Plan::Rule& r = run_.plan->rules[at(a.rule)];
  FeedbackController::Step step = a.ctl->next();
  for (std::size_t k = 0; k < step.values.size(); ++k) setParam(run_, r, k, step.values[k]);
  for (std::string& w : a.ctl->takeWarnings())
    if (run_.log) run_.log->add(LogLevel::Warning, r.rule.block, run_.plan->node(r.node).block->name(), std::move(w));
  return step.evaluate;
}

std::vector<FeedbackResult> FeedbackDriver::iterate() {
  const Plan& p = *run_.plan;
  std::vector<FeedbackResult> results;
  std::vector<Loop> loops;
  for (std::size_t i = 0; i < p.rules.size(); ++i) {
    const Plan::Rule& r = p.rules[i];
    if (std::none_of(r.closure.begin(), r.closure.end(), [&](int n) { return run_.need[at(n)] != 0; })) continue;
    const Block& b = *p.node(r.node).block;
    std::vector<double> current;
    std::vector<std::string> names;
    for (std::size_t k = 0; k < r.specs.size(); ++k) {
      const Block& owner = *p.node(r.paramNode[k]).block;
      current.push_back(paramAsNumber(BlockAccess::value(owner, r.paramIdx[k])).value_or(0.0));
      names.push_back(&owner == &b ? r.rule.params[k].name : owner.name() + "." + r.rule.params[k].name);
    }
    Loop loop{static_cast<int>(i), std::make_unique<FeedbackController>(r.rule, r.specs, current, start_), true};
    loop.ctl->result().block = r.rule.block;
    loop.ctl->result().blockName = b.name();
    loop.ctl->result().paramNames = std::move(names);
    loops.push_back(std::move(loop));
  }
  std::vector<int> todo;
  while (!loops.empty()) {
    bool anyEvaluates = false;
    for (Loop& a : loops) {
      if (a.ctl->finished()) continue;
      if (a.evaluating) evaluate(a);
      a.evaluating = false;
      if (a.ctl->finished()) continue;
      if (propose(a)) a.evaluating = anyEvaluates = true;
    }
    // Finished loops publish their history; those whose chosen values are not the last
    // evaluated (or whose history is consumed) run their blocks once more.
    todo.clear();
    for (Loop& a : loops) {
      if (!a.ctl->finished() || a.rule < 0) continue;
      const Plan::Rule& r = p.rules[at(a.rule)];
      publishHistory(a.rule, a.ctl->result());
      const FeedbackOutcome oc = a.ctl->result().outcome;
      if ((a.ctl->needsCommit() || r.historyConsumed) && oc != FeedbackOutcome::Cancelled) todo.push_back(a.rule);
      results.push_back(a.ctl->result());
      a.rule = -1;  // reported
    }
    if (!anyEvaluates && todo.empty()) break;
    for (const Loop& a : loops)
      if (a.evaluating) todo.push_back(a.rule);
    // The union of the closures to re-run, in topological order.
    if (todo.size() == 1) {
      runBlocks(run_, p.rules[at(todo.front())].closure, arena_);
    } else {
      for (int rule : todo)
        for (int n : p.rules[at(rule)].closure) run_.need[at(n)] = 2;
      run_.list.clear();
      for (int n : p.topo)
        if (run_.need[at(n)] == 2) run_.list.push_back(n), run_.need[at(n)] = 1;
      runBlocks(run_, run_.list, arena_);
    }
    loops.erase(std::remove_if(loops.begin(), loops.end(), [](const Loop& a) { return a.rule < 0; }), loops.end());
  }
  return results;
}

}  // namespace inet
