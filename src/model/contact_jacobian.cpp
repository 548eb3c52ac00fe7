// J_c, paper (47)–(48): rows (toe ẋ, toe ẏ, foot ω) of leg 1, then of leg 2, in Σ0:
//   J_c = [[J_vc1, J_mc1, 0], [J_vc2, 0, J_mc2]]
// built from the toe's mmJ_v (33) and the foot's mmJ_ω = (0, 0, 1 | 1, 1, 1) (34).
// J̇_c q̇ = (mmJ̇_v,toe q̇_pj, 0): the toe's acceleration at q̈ = 0 (kinematics.cpp), and the
// foot's angular row is constant.
#include "model/terms.hpp"

namespace biped9::model {

void compute_contact_jacobian(Data& data) {
  for (int j = 0; j < kNlegs; ++j) {
    const int r = 3 * j, o = leg_offset(j), o_other = leg_offset(1 - j);
    const PointMotion& toe = data.leg[j].toe;
    data.Jc.block<2, 3>(r, 0) = toe.mmJ_v.leftCols<3>();
    data.Jc.block<2, 3>(r, o) = toe.mmJ_v.rightCols<3>();
    data.Jc.block<2, 3>(r, o_other).setZero();
    data.Jc.row(r + 2).setZero();
    data.Jc(r + 2, 2) = 1.0;
    data.Jc.block<1, 3>(r + 2, o).setOnes();

    data.Jcdot_qd.segment<2>(r) = toe.Jdot_qd;
    data.Jcdot_qd(r + 2) = 0.0;
  }
}

}  // namespace biped9::model
