// Linear blend skinning of the humanoid's skin (skinCoord points and normals), as X_ITE computes
// it (hanim-semantics.md §4.3–4.5), column vectors:
//   B_i = T(jointBindingPositions[i]) · R(jointBindingRotations[i]) · S(jointBindingScales[i])
//         for the i-th joint of the `joints` field (Humanoid::jointList)
//   K_i = G_i · B_i                       (G_i: the joint's humanoid-space matrix)
//   p'  = p + Σ_d W_d · K3_{joint(d)} · δ_d  +  Σ_(i,w) w · (K_i·p − p)
//   n'  = n + Σ_(i,w) w · (N_i·n − n),   N_i = ((K3_i)⁻¹)ᵀ, not renormalised
// Weights are additive and not normalised: with weights summing to s the result is
// p·(1 − s) + Σ w·K·p. Any number of influences per vertex; zero weights are dropped.
//
// Choices where the implementations disagree (the standard where it speaks):
// - A single jointBinding* value applies to every joint (ISO/IEC 19774-1, quoted by X3DOM).
//   X_ITE 15 applies it to the first joint only and leaves the others identity. With 2 ≤ n <
//   joint count values, the joints past the end get identity for that component (X_ITE 15),
//   with a warning "skin-binding-count".
// - skinCoordWeight shorter than skinCoordIndex: the missing weights repeat the last weight
//   given (X3DOM, FreeWRL; a single weight applies to all indices, like the binding rule), or
//   1 when the joint gives no weight at all (Castle). Warning "skin-weight-missing" at the
//   joint. X_ITE 15 produces NaN there. Extra weights are ignored ("skin-weight-extra").
// - Indices outside [0, vertexCount) and non-finite weights are skipped with a warning
//   ("skin-index-out-of-range", "skin-weight-not-finite"), one per joint.
// - Joint displacers move skin vertices, rotated and scaled by their joint's K3 (X_ITE).
//   Segment displacers follow the standard: they move the segment's own `coord` points in the
//   segment's local space (displaceSegmentPoints); the segment's geometry is drawn under its
//   joint, which transforms them once. X_ITE also multiplies by the segment's modelview,
//   which applies the joint's rotation twice.
// - skinBindingCoords/skinBindingNormals are not used (X_ITE ignores them too).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hanim/humanoid.h"

namespace hanim {

// Everything that does not change per frame, built once per humanoid (ozz's skinning-job
// inputs): influences grouped by vertex (CSR), binding matrices and joint displacements.
struct SkinBinding {
  int vertexCount = 0;
  int jointCount = 0;
  std::vector<Affine> bindings;  // B per joint, by tree index (identity when not given)
  // Influences of vertex v: entries [start[v], start[v+1]) of joint/weight.
  std::vector<std::int32_t> start;
  std::vector<std::int32_t> joint;  // tree index
  std::vector<double> weight;
  std::vector<double> restWeight;  // per vertex 1 − Σw: the share the rest point keeps
  struct Displacement {
    std::int32_t vertex, joint;
    Vec3 offset;  // W_d · δ
  };
  std::vector<Displacement> displacements;  // joint displacers, sorted by vertex

  std::int64_t influenceCount() const { return static_cast<std::int64_t>(joint.size()); }
};

// The humanoid's skinCoord points (`point` of the Coordinate node); empty when none.
std::vector<Vec3> skinCoordPoints(const Humanoid& h);
// The humanoid's skinNormal vectors; empty when none.
std::vector<Vec3> skinNormalVectors(const Humanoid& h);

// Builds the binding. `vertexCount` < 0 takes the number of skinCoord points. Warnings as in
// the header comment, located at the joint or the humanoid; an error "skin-without-coord" when
// joints have skinCoordIndex values but the humanoid has no skinCoord (and vertexCount < 0).
// `file` names the source in diagnostics.
Result<SkinBinding> bindSkin(const Humanoid& h, int vertexCount = -1, const std::string& file = {});

// Per-frame matrices, caller-owned: K_i as 3×4 row-major (12 doubles per joint) and N_i as
// 3×3 row-major (9 doubles per joint).
struct SkinMatrices {
  std::vector<double> k;
  std::vector<double> n;
};
void resizeSkinMatrices(const SkinBinding& b, SkinMatrices& out);

// K_i = G_i · B_i (and N_i when `normals`), from humanoid-space joint matrices
// (computeJointMatrices). A singular K3 gives N_i = the cofactor matrix (finite, the right
// direction). False when sizes do not match.
bool computeSkinMatrices(const SkinBinding& b, std::span<const Affine> joints, SkinMatrices& out,
                         bool normals = true);

// The hot loops, without allocation. `rest` and `out` have vertexCount entries and may not
// overlap. False (and `out` untouched) when sizes do not match.
bool skinPoints(const SkinBinding& b, const SkinMatrices& m, std::span<const Vec3> rest,
                std::span<Vec3> out);
bool skinNormals(const SkinBinding& b, const SkinMatrices& m, std::span<const Vec3> rest,
                 std::span<Vec3> out);

// All in one for convenience (allocates the matrices): skinned points in humanoid space.
std::vector<Vec3> skinnedPoints(const SkinBinding& b, std::span<const Affine> joints,
                                std::span<const Vec3> rest);

// A segment's own `coord` points (deformable segment meshes); empty when none.
std::vector<Vec3> segmentCoordPoints(const Humanoid& h, int segment);
// Segment displacers: out = rest + Σ_d W_d · δ_d in the segment's local space. Indices out of
// range are skipped. False when `segment` is invalid or sizes differ.
bool displaceSegmentPoints(const Humanoid& h, int segment, std::span<const Vec3> rest,
                           std::span<Vec3> out);

}  // namespace hanim
