// The runs of a study: every parameter point (grid or zip of the swept values) times every
// Monte Carlo sample. Run index = point × samples + sample, so the index alone names a run on
// every engine (a Slurm array task, a local worker process).
#pragma once

#include <string>
#include <vector>

#include "model/validation.hpp"
#include "study/study_definition.hpp"

namespace catenaria::study {

struct RunSpec {
    int index = 0;
    int point = 0;               // parameter point, 0-based
    int sample = 0;              // Monte Carlo sample, 0-based
    std::vector<double> values;  // one per swept parameter, in the order of the definition
};

// Number of parameter points (1 without swept parameters). Requires a checked definition.
int pointCount(const StudyDefinition& d);
int runCount(const StudyDefinition& d);
// The values of every swept parameter at point p.
std::vector<double> pointValues(const StudyDefinition& d, int point);
RunSpec runSpec(const StudyDefinition& d, int index);

// Problems of a definition that make it unusable, each one sentence naming the field (the
// study file's reader adds those about the file itself). Empty when the study can be expanded.
std::vector<std::string> validateStudy(const StudyDefinition& d);

// The values of a range: from, from + step, … up to `to` (inclusive within 1e-9 step),
// computed as from + k·step so that no rounding accumulates.
std::vector<double> rangeValues(double from, double to, double step);

inline constexpr int kMaxRuns = limits::kMaxStudyRuns;  // model/validation.hpp

}  // namespace catenaria::study
