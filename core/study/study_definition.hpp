// A study: one base case run many times, with swept parameters and/or random geometry
// deviations (docs/study-format.md). Plain structs, SI units (m, m³ for PSDs); the base case
// and the parameter paths stay text here because they address the case file (db/ patches the
// case JSON by path and reads it with the one case reader, so every run is validated like a
// case file).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "study/study_statistics.hpp"

namespace catenaria::study {

// A numeric field of the case file, addressed by a path such as "operation.speed_kmh" or
// "catenaries[0].spans[3].length_m", and the values it takes (in the case file's unit).
struct SweptParameter {
    std::string path;
    std::vector<double> values;
};

// How several swept parameters combine: every combination (grid: the first parameter varies
// slowest) or element by element (zip: all lists have the same length).
enum class Combination { Grid, Zip };

// One-sided PSD of the vertical contact-wire irregularity, S(n) in m²/(1/m) = m³ against the
// spatial frequency n = 1/λ (1/m), realized over the band [minWavelength, maxWavelength].
struct IrregularityPsd {
    enum class Form { Table, PowerLaw };
    Form form = Form::PowerLaw;
    // Table: wavelengths (m) and PSD values (m³), interpolated linearly in log–log.
    std::vector<double> tableWavelength;
    std::vector<double> tablePsd;
    // Power law: S(n) = referencePsd · (n / n_ref)^(−exponent), n_ref = 1 / referenceWavelength.
    double referencePsd = 0.0;         // m³
    double referenceWavelength = 0.0;  // m
    double exponent = 0.0;             // −
    double minWavelength = 0.0;        // m, band
    double maxWavelength = 0.0;        // m
    // When set, S is scaled so that its integral over the band (the profile's variance) is
    // rms²: the amplitude of the irregularity in metres, the PSD only giving its shape.
    std::optional<double> rms;  // m
    int components = 200;       // cosines in the realized profile
};

// The random deviations of a built line from its drawing, each absent unless given. Gaussian
// errors have zero mean and the standard deviation given (m).
// How a sample's errors become a line (docs/study-format.md, "Deviations"):
//  - AsBuilt: droppers are cut to the schedule of the drawing (with its irregularity), each
//    cut length off by its error; the supports stand off by theirs; the sample is hung by the
//    as-built statics, where a dropper may hang slack (counted, never refused);
//  - DesignedHeights: the errors become new designed contact-wire heights and the statics
//    compute new dropper lengths for them (the realization before issue 23; kept by name to
//    compare: it holds the wire the full error lower and refuses a sample that would need a
//    compressive dropper).
enum class Realization { AsBuilt, DesignedHeights };

struct DeviationModel {
    std::optional<double> dropperLengthSigma;    // m: each dropper cut this much too long
    std::optional<double> dropperPositionSigma;  // m along the span
    std::optional<double> supportHeightSigma;    // m: contact and messenger point of a support
    std::optional<IrregularityPsd> irregularity;
    Realization realization = Realization::AsBuilt;
    bool any() const {
        return dropperLengthSigma || dropperPositionSigma || supportHeightSigma || irregularity;
    }
    // Whether the designed contact-wire heights at the droppers are changed (then every
    // dropper of a deviated case carries its own designed height).
    bool changesHeights() const { return dropperLengthSigma || supportHeightSigma || irregularity; }
};

struct StudyDefinition {
    std::string name;
    std::string description;
    std::string baseCase;  // a case name (catalogue or bundled) or a case file
    std::vector<SweptParameter> parameters;
    Combination combination = Combination::Grid;
    DeviationModel deviations;
    std::uint64_t seed = 1;  // the study's random seed
    int samples = 1;         // Monte Carlo samples per parameter point (1 without deviations)
    std::vector<Statistic> statistics = allStatistics();
};

}  // namespace catenaria::study
