// The pipeline of the model, as named stages (cf. MuJoCo's mj_forward): kinematics first, then
// each term of (41) from it.
#include "model/terms.hpp"

#include "model/kinematics.hpp"

namespace biped9::model {

void compute_terms(const Robot& robot, const VectorQ& q, const VectorQ& qd, Data& data) {
  data.q = q;
  data.qd = qd;
  forward_kinematics(robot, data);
  compute_mass_matrix(robot, data);
  compute_coriolis(robot, data);
  compute_gravity(robot, data);
  compute_contact_jacobian(data);
}

}  // namespace biped9::model
