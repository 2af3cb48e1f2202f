// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: the checks a set of corresponding shapes must pass before a network is
// built on them, and of the weights of a blend. Each fault throws Error with a message that
// names the shape and the fix.
#pragma once

#include "springblend/Types.h"

#include <string>
#include <vector>

namespace springblend
{

/// "the source" for shape 0, "target k" for shape k.
std::string ShapeName(size_t shape);

/// `shapes` (#P by 3 each, source first) with one shared #F by 3 triangle list: at least two
/// shapes, the same point count, finite coordinates, valid triangle ids, every point used by
/// a triangle, no two source points at the same place, no zero-area triangle in any shape.
void ValidateShapes(const std::vector<Points>& shapes, const Triangles& triangles);

/// One finite weight per shape (`shapeCount`, source first), summing to 1 (within 1e-6).
void ValidateWeights(const std::vector<double>& weights, size_t shapeCount);

} // namespace springblend
