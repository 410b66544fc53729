// Right pseudo-inverse of a task Jacobian, damped near singularities, and its time derivative.
#pragma once

#include "subtask/types.hpp"

namespace subtask {

struct DampingParams {
  // Below this smallest singular value of J the inverse is damped [m/rad for position rows].
  double sigma_threshold = 1e-3;
  // Damping factor reached at sigma_min = 0; lambda^2 = (1 - (sigma_min / threshold)^2) *
  // lambda_max^2 in between (Nakamura's variable damping, continuous at the threshold).
  double lambda_max = 1e-2;
};

// J# = J^T (J J^T + lambda^2 I)^-1 for J of full row rank m <= 6, m < n; lambda = 0 above the
// threshold, where J# is the Moore-Penrose pseudo-inverse J+.
struct PseudoInverse {
  MatrixNM J_pinv;      // n x m
  MatrixM A_inv;        // (J J^T + lambda^2 I)^-1, m x m
  double sigma_min = 0.0;
  double det_JJt = 0.0;  // det(J J^T), undamped: the squared manipulability
  double lambda = 0.0;   // 0 unless damped
  bool damped = false;
};

void compute_pseudo_inverse(const MatrixMN& J, const DampingParams& params, PseudoInverse& out);

// d/dt J+ = Jdot^T A^-1 - J^T A^-1 (Jdot J^T + J Jdot^T) A^-1 with A = J J^T (undamped, full row
// rank). The controller needs only (J+ Jdot J+ + Jdot+) = (I - J+ J) Jdot^T A^-1; this is for
// checking that identity.
void pseudo_inverse_derivative(const MatrixMN& J, const MatrixMN& Jdot, MatrixNM& Jdot_pinv);

}  // namespace subtask
