#include "model/simulation_case.hpp"

namespace catenaria {

bool hasCutLengths(const SimulationCase& c) {
    for (const Catenary& cat : c.catenaries) {
        for (const Span& s : cat.spans)
            for (const Dropper& d : s.droppers)
                if (d.cutLength)
                    return true;
        for (std::size_t i = 0; i <= cat.spans.size(); ++i)
            if (const auto& sw = cat.support(i).stitchWire)
                for (const StitchDropper& d : sw->droppers)
                    if (d.cutLength)
                        return true;
    }
    return false;
}

bool usesAsBuiltStatics(const SimulationCase& c) {
    switch (c.statics) {
        case StaticsMode::Design:
            return false;
        case StaticsMode::AsBuilt:
            return true;
        case StaticsMode::Automatic:
            break;
    }
    return hasCutLengths(c);
}

}  // namespace catenaria
