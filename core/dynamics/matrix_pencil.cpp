#include "dynamics/matrix_pencil.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>

#include "gustwb/error.hpp"

namespace gustwb::dynamics {

PencilFit matrixPencil(std::span<const double> y, double dt, int order, double threshold) {
  const auto N = Eigen::Index(y.size());
  if (N < 8) throw Error("matrix pencil: " + std::to_string(N) + " samples; at least 8 are needed");
  if (!(dt > 0.0)) throw Error("matrix pencil: the sampling interval must be > 0");
  const Eigen::Map<const Eigen::VectorXd> samples(y.data(), N);
  if (!(samples.norm() > 0.0)) throw Error("matrix pencil: the signal is zero throughout");
  const Eigen::Index L = N / 3;  // pencil parameter, N/3 (Hua and Sarkar's recommendation)
  if (order > int(L))
    throw Error("matrix pencil: order " + std::to_string(order) + " needs at least " +
                std::to_string(3 * order) + " samples; there are " + std::to_string(N));
  // Hankel matrix (N - L) x (L + 1): Y(r, c) = y_{r + c}.
  Eigen::MatrixXd Y(N - L, L + 1);
  for (Eigen::Index r = 0; r < N - L; ++r)
    for (Eigen::Index c = 0; c <= L; ++c) Y(r, c) = y[std::size_t(r + c)];
  const Eigen::BDCSVD<Eigen::MatrixXd> svd(Y, Eigen::ComputeThinV);
  const Eigen::VectorXd& sv = svd.singularValues();
  Eigen::Index M = order;
  if (M <= 0) {
    M = 0;
    while (M < sv.size() && sv[M] > threshold * sv[0]) ++M;
  }
  M = std::min<Eigen::Index>(M, L);
  const Eigen::MatrixXd V = svd.matrixV().leftCols(M);  // (L + 1) x M
  const Eigen::MatrixXd V1 = V.topRows(L), V2 = V.bottomRows(L);
  const Eigen::MatrixXd A = V1.completeOrthogonalDecomposition().pseudoInverse() * V2;
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(A.transpose()).eigenvalues();

  // Residues: least squares of the Vandermonde system Z R = y, Z(k, i) = z_i^k.
  Eigen::MatrixXcd Z(N, M);
  for (Eigen::Index i = 0; i < M; ++i) {
    std::complex<double> p = 1.0;
    for (Eigen::Index k = 0; k < N; ++k) {
      Z(k, i) = p;
      p *= z[i];
    }
  }
  const Eigen::VectorXcd R = Z.colPivHouseholderQr().solve(samples.cast<std::complex<double>>());
  PencilFit fit;
  fit.order = int(M);
  fit.residual = (Z * R - samples.cast<std::complex<double>>()).norm() / samples.norm();
  for (Eigen::Index i = 0; i < M; ++i) {
    const std::complex<double> s = std::log(z[i]) / dt;
    if (s.imag() < -1e-12 * std::abs(s)) continue;  // the pair's other half
    PencilMode m;
    const bool real = std::abs(s.imag()) <= 1e-12 * std::abs(s) || std::abs(z[i].imag()) == 0.0;
    m.frequency = real ? 0.0 : s.imag() / (2.0 * M_PI);
    m.sigma = s.real();
    m.damping = std::abs(s) > 0.0 ? -s.real() / std::abs(s) : 0.0;
    m.amplitude = (real ? 1.0 : 2.0) * std::abs(R[i]);
    m.phase = std::arg(R[i]);
    fit.modes.push_back(m);
  }
  std::sort(fit.modes.begin(), fit.modes.end(),
            [](const PencilMode& a, const PencilMode& b) { return a.amplitude > b.amplitude; });
  return fit;
}

}  // namespace gustwb::dynamics
