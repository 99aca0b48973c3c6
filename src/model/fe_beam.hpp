#pragma once
// Inline FE beam meshes of <bs:superelement> (S frame, see superelement_spec.hpp).
#include <Eigen/Sparse>

#include <map>
#include <string>
#include <vector>

#include "src/model/superelement_spec.hpp"

namespace boresight::model {

/// Assembled FE model of an inline mesh: 6 DOF per node (tx ty tz rx ry rz in S).
struct FeBeamModel {
    std::vector<std::string> nodeNames;
    std::map<std::string, int> nodeIndex;
    Eigen::SparseMatrix<double> K, M;
};

/// Assemble the Timoshenko beam elements (consistent mass). Throws InputError
/// (file, element, reason) for unknown nodes, zero-length elements,
/// non-positive properties, free nodes and meshes not connected to the
/// interface node.
FeBeamModel assembleBeamMesh(const SuperelementSpec& se, const std::string& file);

}  // namespace boresight::model
