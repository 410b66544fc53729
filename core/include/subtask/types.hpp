// Fixed-capacity linear-algebra types shared by the whole core.
//
// Frame notation (used on every public symbol): B is the arm's base frame, Ji the frame of
// joint i (it turns with q_i), E the end-effector (flange plus tool offset). p_BE is the
// position of E in B, R_BE the rotation from E to B, J_BE the geometric Jacobian of E in B.
// Units are SI: m, rad, s, kg, N m.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace subtask {

// Largest chain the fixed-capacity storage holds; sizes up to this never touch the heap.
inline constexpr int kMaxJoints = 16;

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;

// Joint-space vector of size n <= kMaxJoints (q [rad], qd [rad/s], tau [N m], ...).
using VectorN = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxJoints, 1>;
// n x n joint-space matrix (mass matrix [kg m^2], projectors).
using MatrixN = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints,
                              kMaxJoints>;
// 6 x n geometric Jacobian: rows 0..2 linear velocity [m/s], rows 3..5 angular velocity [rad/s].
using Matrix6N = Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
// m x n task Jacobian, m <= 6.
using MatrixMN =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, kMaxJoints>;
// n x m (pseudo-inverses).
using MatrixNM =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kMaxJoints, 6>;
// m x m task-space matrix.
using MatrixM = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 6, 6>;
// Task-space vector of size m <= 6.
using VectorM = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 6, 1>;

}  // namespace subtask
