// Statics of a whole case: for every catenary the mesh, the dropper-length calculation, the
// check of the assembled model, matrix sizes and the contact-wire elasticity of a chosen span.
#pragma once

#include <memory>
#include <vector>

#include "fem/catenary_assembly.hpp"
#include "fem/catenary_mesh.hpp"
#include "model/simulation_case.hpp"
#include "statics/catenary_statics.hpp"
#include "statics/elasticity.hpp"

namespace catenaria::statics {

struct CatenaryStatics {
    std::unique_ptr<fem::CatenaryMesh> mesh;
    fem::CatenaryDesign design;
    fem::CatenaryMatrices matrices;
    StaticCheck check;
    long nnzK = 0;  // stored non-zeros of K (both triangles) on the free DOFs
    long nnzL = 0;  // non-zeros of its factor L
    double assemblySeconds = 0.0, factorSeconds = 0.0;
};

struct LineStatics {
    std::vector<CatenaryStatics> catenaries;
    int dofs() const;
};

// Runs the statics of every catenary of the case (validated first; throws InputError).
LineStatics solveLineStatics(const SimulationCase& c);

}  // namespace catenaria::statics
