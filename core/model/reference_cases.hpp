// Built-in reference cases, independent of any file: the EN 50318:2002 reference catenary and
// pantograph with the provenance tag of every value (shared/reference/en50318-2002.md), and the
// INDICA test battery lines (shared/reference/indica-battery.md). The bundled JSON case files in
// resources/ hold the same values; tests/db checks that they agree field by field.
#pragma once

#include "model/simulation_case.hpp"

namespace catenaria {

// EN 50318:2002 reference case at 250 or 300 km/h, under the modelling rules of the reference
// run (start 10 m, stop 590 m, window 240–360 m, 20 Hz filter, penalty 50 kN/m).
SimulationCase en50318Case(double speedKmh);

// The reference case cut to `spans` spans (the first and last one not evaluated), 0.5 m
// elements, no snapshots: the quick line of the tests and comparisons.
SimulationCase en50318ShortLine(double speedKmh, int spans = 4);

Catenary en50318Catenary();
PantographType en50318Pantograph();

// Two EN 50318 catenaries of `spans` spans each overlapping over `overlapSpans` spans: the
// outgoing wire rises by `rise` over its last span to its end support, the incoming one descends
// from `rise` above working height over its first span; both anchored (fixed) at their ends.
// Pantographs (two contact elements each) `spacing` apart at `speedKmh`.
SimulationCase overlapCase(int spans, int overlapSpans, double rise, int pantographs,
                           double spacing, double speedKmh);
// The bundled `overlap-demo`: 10 + 10 spans, 2-span overlap, 0.3 m rise, two pantographs 200 m
// apart at 250 km/h.
SimulationCase overlapDemoCase();

// INDICA battery test 1–5 (Table 1) with n pantographs 20 m apart at 200 km/h.
SimulationCase indicaCase(int test, int pantographs);

}  // namespace catenaria
