// WORKAROUND (remove when the library is fixed): include/ardl/spatial/spatial.hpp calls
// Eigen's MatrixBase::cross() but includes only <Eigen/Core>, which declares cross() and leaves
// its definition to <Eigen/Geometry>. Where GCC does not inline a call, libardl.so is left with
// undefined references to these two instantiations, and every executable linking it fails with
// "undefined reference to ...MatrixBase<Matrix<double,3,1>>::cross<...>". The fix is
// `#include <Eigen/Geometry>` in spatial.hpp. Until then this file provides the definitions (as
// weak symbols, so it stays harmless once the library defines them itself).
#include <Eigen/Core>
#include <Eigen/Geometry>

using V3 = Eigen::Matrix<double, 3, 1>;
using V3Diff = Eigen::CwiseBinaryOp<Eigen::internal::scalar_difference_op<double, double>,
                                    const V3, const V3>;

template Eigen::MatrixBase<V3>::cross_product_return_type<V3>::type
Eigen::MatrixBase<V3>::cross<V3>(const Eigen::MatrixBase<V3>&) const;
template Eigen::MatrixBase<V3>::cross_product_return_type<V3Diff>::type
Eigen::MatrixBase<V3>::cross<V3Diff>(const Eigen::MatrixBase<V3Diff>&) const;
