// Chapter 03's lesson on the CPU: the matrix that carries normals into world space.
#pragma once

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>

namespace lesson {

// transpose(inverse(M)) of the model matrix's 3x3 part (translation dropped). For a rotation it
// equals M itself; for a scale it divides instead of multiplying, which keeps normals
// perpendicular to the surface. A singular M (an object flattened by a zero scale) has no
// inverse; then the cofactor matrix, which the inverse-transpose is a multiple of, is returned.
glm::mat3 normal_matrix(const glm::mat4& model);

// The cofactor matrix of m: det(m) * transpose(inverse(m)), computed without dividing.
glm::mat3 cofactor(const glm::mat3& m);

}  // namespace lesson
