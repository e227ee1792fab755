#include "statics/line_statics.hpp"

#include <chrono>

#include "linalg/sparse_factor.hpp"
#include "model/validation.hpp"
#include "statics/as_built_statics.hpp"

namespace catenaria::statics {

int LineStatics::dofs() const {
    int n = 0;
    for (const auto& c : catenaries)
        n += c.mesh->dofCount();
    return n;
}

LineStatics solveLineStatics(const SimulationCase& c) {
    requireValid(validateCase(c));
    using Clock = std::chrono::steady_clock;
    LineStatics out;
    for (std::size_t i = 0; i < c.catenaries.size(); ++i) {
        CatenaryStatics cs;
        cs.mesh = std::make_unique<fem::CatenaryMesh>(c.catenaries[i], c.solver.maxElementLength);
        const std::string where = "catenary " + std::to_string(i + 1);
        const bool asBuilt = usesAsBuiltStatics(c);
        cs.design = designCatenary(
            *cs.mesh, where, asBuilt ? DesignRule::AllowCompression : DesignRule::TensionOnly);
        if (asBuilt) {
            AsBuiltStatics ab = solveAsBuilt(*cs.mesh, cs.design, where);
            cs.design = std::move(ab.design);
            cs.check = std::move(ab.check);
        }
        const auto t0 = Clock::now();
        cs.matrices = fem::assembleCatenary(*cs.mesh, cs.design);
        const auto t1 = Clock::now();
        linalg::SparseFactor f;
        f.factorize(cs.matrices.stiffness);
        const auto t2 = Clock::now();
        cs.assemblySeconds = std::chrono::duration<double>(t1 - t0).count();
        cs.factorSeconds = std::chrono::duration<double>(t2 - t1).count();
        cs.nnzK = cs.matrices.stiffness.nonZeros();
        cs.nnzL = f.nnzL();
        if (!asBuilt)
            cs.check = checkAssembledStatics(*cs.mesh, cs.design);
        out.catenaries.push_back(std::move(cs));
    }
    return out;
}

}  // namespace catenaria::statics
