#pragma once
// The keys of the metrics.json a run writes (docs/outputs.md), as the loader needs them to
// check `expect:` before anything runs: a check naming a metric that no run of this scenario
// writes is an input error (exit 2), with the nearest name as a suggestion. The document is
// made by tools/sim/run_metrics.cpp (RunMetrics::toJson); the test
// MetricNames.EveryWrittenLeafIsKnownAndEveryKnownNameIsWritten runs scenarios and checks that
// this catalogue and their documents name the same leaves. A new key of metrics.json goes here.

#include <optional>
#include <string>
#include <vector>

#include "scenario/spec.hpp"

namespace formsim {

/// What kind of value a metric is.
enum class MetricKind { Number, Boolean, Text };

/// One leaf of metrics.json: its dotted path, with list indices written as `[n]` (an index
/// in 0..n−1: final_offsets.[count].[2]) or `[]` (a list whose length the run decides:
/// collisions.events.[].time).
struct MetricName {
  std::string pattern;
  MetricKind kind = MetricKind::Number;
};

/// Every leaf a run of `spec` may write (those only written when they happen, like message
/// or a contact event, included).
std::vector<MetricName> metricNames(const ScenarioSpec& spec);
/// The same from what decides them: the robot count and the kind of law.
std::vector<MetricName> metricNames(int count, FormationKind formation);

/// Whether the dotted `metric` (e.g. final_offsets.3.0) is the leaf `pattern`.
bool matchesMetric(const std::string& metric, const std::string& pattern);

/// The catalogue entry `metric` names, or nothing.
std::optional<MetricName> findMetric(const std::vector<MetricName>& names, const std::string& metric);

/// Why `metric` cannot be checked by `expect:` ("" when it can): no such metric (with the
/// nearest names), a group of metrics (with its leaves), or text. Booleans can be checked
/// (true is 1, false is 0).
std::string expectProblem(const std::vector<MetricName>& names, const std::string& metric);
/// The same for a run of `spec`, which also names a metric of the other kind of law.
std::string expectProblem(const ScenarioSpec& spec, const std::string& metric);

}  // namespace formsim
