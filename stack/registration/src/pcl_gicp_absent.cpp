// register_pcl_gicp for programs built without PCL (the target
// aimbot_stack_registration_without_pcl): the `aimbot` command's own
// process links only what `register` needs and hands `--method gicp` to the
// full program before any registration runs (tools/src/main.cpp), so this
// definition exists to satisfy the linker. Should a caller still ask for
// PCL's GICP here, the answer is a refused result naming the reason, never
// a wrong pose: the judgement's fallback (the initial guess) is returned.
#include "registration_internal.hpp"

namespace aimbot::stack::detail {

RegistrationResult register_pcl_gicp(const PointCloud& /*source*/, const PointCloud& /*target*/, const Eigen::Isometry3d& init,
                                     const RegistrationOptions& /*options*/, const Judge& /*judge*/) {
  RegistrationResult r;
  r.T_target_source = init;
  r.converged = false;
  r.failure = "gicp: PCL's GICP is not linked into this program (link aimbot_stack_registration)";
  return r;
}

}  // namespace aimbot::stack::detail
