// SPDX-License-Identifier: BSD-3-Clause
// SpringBlend solver: removing the rigid motions from a step of a network without fixed
// points.
#pragma once

#include "springblend/Types.h"

#include <Eigen/Core>

namespace springblend
{

/// Without fixed points the energy is blind to rigid motion; the linearized rotations are
/// near-null directions of the Hessian along which a Newton step would swing far and leave
/// the springs stretched (a linearized rotation is not a rotation). The gradient has no
/// component along rigid motions, so removing them from the step keeps it a descent
/// direction and changes nothing but the drift.
/// `x`: #P by 3 positions; `step`: 3#P step (x0, y0, z0, x1, ...), made orthogonal (least
/// squares) to the six linearized rigid motions about the centroid of `x`.
void RemoveRigidMotion(const Points& x, Eigen::VectorXd& step);

} // namespace springblend
