#include "linalg/sparse_factor.hpp"

#include <Eigen/CholmodSupport>
#include <Eigen/SparseCholesky>

#include "linalg/banded_ldlt.hpp"
#include "linalg/partitioned_band_ldlt.hpp"

namespace catenaria::linalg {

const char* backendName(FactorBackend b) {
    switch (b) {
        case FactorBackend::EigenNatural:
            return "Eigen SimplicialLDLT (natural ordering)";
        case FactorBackend::EigenAmd:
            return "Eigen SimplicialLDLT (AMD ordering)";
        case FactorBackend::Cholmod:
            return "CHOLMOD (SuiteSparse)";
        case FactorBackend::Banded:
            return "banded LDLT";
        case FactorBackend::PartitionedBanded:
            return "banded LDLT in independent blocks";
    }
    return "?";
}

struct SparseFactor::Impl {
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::NaturalOrdering<int>> natural;
    Eigen::SimplicialLDLT<SparseMatrix, Eigen::Lower, Eigen::AMDOrdering<int>> amd;
    Eigen::CholmodDecomposition<SparseMatrix, Eigen::Lower> cholmod;
    BandedLdlt banded;
    PartitionedBandLdlt partitioned;
    long nnz = 0;
};

SparseFactor::SparseFactor(FactorBackend backend)
    : m_backend(backend), m_impl(std::make_unique<Impl>()) {}
SparseFactor::~SparseFactor() = default;
SparseFactor::SparseFactor(SparseFactor&&) noexcept = default;
SparseFactor& SparseFactor::operator=(SparseFactor&&) noexcept = default;

bool SparseFactor::factorize(const SparseMatrix& a) {
    switch (m_backend) {
        case FactorBackend::EigenNatural:
            m_impl->natural.compute(a);
            if (m_impl->natural.info() != Eigen::Success)
                return false;
            if ((m_impl->natural.vectorD().array() <= 0.0).any())
                return false;
            m_impl->nnz = m_impl->natural.matrixL().nestedExpression().nonZeros();
            return true;
        case FactorBackend::EigenAmd:
            m_impl->amd.compute(a);
            if (m_impl->amd.info() != Eigen::Success)
                return false;
            if ((m_impl->amd.vectorD().array() <= 0.0).any())
                return false;
            m_impl->nnz = m_impl->amd.matrixL().nestedExpression().nonZeros();
            return true;
        case FactorBackend::Cholmod: {
            m_impl->cholmod.setMode(Eigen::CholmodAuto);
            m_impl->cholmod.compute(a);
            if (m_impl->cholmod.info() != Eigen::Success)
                return false;
            // Common.lnz: non-zeros of L as counted by cholmod_analyze.
            m_impl->nnz = static_cast<long>(m_impl->cholmod.cholmod().lnz);
            return true;
        }
        case FactorBackend::Banded:
            if (!m_impl->banded.factorize(a))
                return false;
            m_impl->nnz = m_impl->banded.storedEntries();
            return true;
        case FactorBackend::PartitionedBanded:
            if (!m_impl->partitioned.factorize(a))
                return false;
            m_impl->nnz = m_impl->partitioned.storedEntries();
            return true;
    }
    return false;
}

void SparseFactor::solveInPlace(Vector& b) const {
    switch (m_backend) {
        case FactorBackend::EigenNatural:
            b = m_impl->natural.solve(b);
            break;
        case FactorBackend::EigenAmd:
            b = m_impl->amd.solve(b);
            break;
        case FactorBackend::Cholmod:
            b = m_impl->cholmod.solve(b);
            break;
        case FactorBackend::Banded:
            m_impl->banded.solveInPlace(b);
            break;
        case FactorBackend::PartitionedBanded:
            m_impl->partitioned.solveInPlace(b);
            break;
    }
}

void SparseFactor::solveInPlace(Vector& b, const Vector& d, const Vector& q) const {
    if (m_backend == FactorBackend::PartitionedBanded) {
        m_impl->partitioned.solveInPlace(b, d, q);
        return;
    }
    solveInPlace(b);
    b.array() += d.array() * q.array();
}

Vector SparseFactor::solve(const Vector& b) const {
    Vector x = b;
    solveInPlace(x);
    return x;
}

long SparseFactor::nnzL() const {
    return m_impl->nnz;
}

}  // namespace catenaria::linalg
