#include "fap/fap_table.h"

namespace facestyler {
namespace {

using U = FapUnit;
using M = FapMotion;
constexpr glm::vec3 kUp{0, 1, 0}, kDown{0, -1, 0}, kLeft{1, 0, 0}, kRight{-1, 0, 0}, kForward{0, 0, 1};
// Rotation axes for AU FAPs: positive pitch looks/turns down, positive yaw turns to the
// person's left, positive roll tilts to the right (right-handed rotations about these axes).
constexpr glm::vec3 kPitchAxis{1, 0, 0}, kYawAxis{0, 1, 0}, kRollAxis{0, 0, 1};

constexpr std::array<FapInfo, kFapCount> kFaps{{
    {1, "viseme", U::None, false, M::HighLevel, {}, {0, 0}},
    {2, "expression", U::None, false, M::HighLevel, {}, {0, 0}},
    {3, "open_jaw", U::MNS, false, M::Translate, kDown, {2, 1}},
    {4, "lower_t_midlip", U::MNS, true, M::Translate, kDown, {2, 2}},
    {5, "raise_b_midlip", U::MNS, true, M::Translate, kUp, {2, 3}},
    {6, "stretch_l_cornerlip", U::MW, true, M::Translate, kLeft, {2, 4}},
    {7, "stretch_r_cornerlip", U::MW, true, M::Translate, kRight, {2, 5}},
    {8, "lower_t_lip_lm", U::MNS, true, M::Translate, kDown, {2, 6}},
    {9, "lower_t_lip_rm", U::MNS, true, M::Translate, kDown, {2, 7}},
    {10, "raise_b_lip_lm", U::MNS, true, M::Translate, kUp, {2, 8}},
    {11, "raise_b_lip_rm", U::MNS, true, M::Translate, kUp, {2, 9}},
    {12, "raise_l_cornerlip", U::MNS, true, M::Translate, kUp, {2, 4}},
    {13, "raise_r_cornerlip", U::MNS, true, M::Translate, kUp, {2, 5}},
    {14, "thrust_jaw", U::MNS, false, M::Translate, kForward, {2, 1}},
    {15, "shift_jaw", U::MW, true, M::Translate, kRight, {2, 1}},
    {16, "push_b_lip", U::MNS, true, M::Translate, kForward, {2, 3}},
    {17, "push_t_lip", U::MNS, true, M::Translate, kForward, {2, 2}},
    {18, "depress_chin", U::MNS, true, M::Translate, kUp, {2, 10}},
    {19, "close_t_l_eyelid", U::IRISD, true, M::Translate, kDown, {3, 1}},
    {20, "close_t_r_eyelid", U::IRISD, true, M::Translate, kDown, {3, 2}},
    {21, "close_b_l_eyelid", U::IRISD, true, M::Translate, kUp, {3, 3}},
    {22, "close_b_r_eyelid", U::IRISD, true, M::Translate, kUp, {3, 4}},
    {23, "yaw_l_eyeball", U::AU, true, M::Rotate, kYawAxis, {3, 5}},
    {24, "yaw_r_eyeball", U::AU, true, M::Rotate, kYawAxis, {3, 6}},
    {25, "pitch_l_eyeball", U::AU, true, M::Rotate, kPitchAxis, {3, 5}},
    {26, "pitch_r_eyeball", U::AU, true, M::Rotate, kPitchAxis, {3, 6}},
    {27, "thrust_l_eyeball", U::ES, true, M::Translate, kForward, {3, 5}},
    {28, "thrust_r_eyeball", U::ES, true, M::Translate, kForward, {3, 6}},
    {29, "dilate_l_pupil", U::IRISD, true, M::Scale, {}, {3, 5}},
    {30, "dilate_r_pupil", U::IRISD, true, M::Scale, {}, {3, 6}},
    {31, "raise_l_i_eyebrow", U::ENS, true, M::Translate, kUp, {4, 1}},
    {32, "raise_r_i_eyebrow", U::ENS, true, M::Translate, kUp, {4, 2}},
    {33, "raise_l_m_eyebrow", U::ENS, true, M::Translate, kUp, {4, 3}},
    {34, "raise_r_m_eyebrow", U::ENS, true, M::Translate, kUp, {4, 4}},
    {35, "raise_l_o_eyebrow", U::ENS, true, M::Translate, kUp, {4, 5}},
    {36, "raise_r_o_eyebrow", U::ENS, true, M::Translate, kUp, {4, 6}},
    {37, "squeeze_l_eyebrow", U::ES, true, M::Translate, kRight, {4, 1}},
    {38, "squeeze_r_eyebrow", U::ES, true, M::Translate, kLeft, {4, 2}},
    {39, "puff_l_cheek", U::ES, true, M::Translate, kLeft, {5, 1}},
    {40, "puff_r_cheek", U::ES, true, M::Translate, kRight, {5, 2}},
    {41, "lift_l_cheek", U::ENS, false, M::Translate, kUp, {5, 3}},
    {42, "lift_r_cheek", U::ENS, false, M::Translate, kUp, {5, 4}},
    {43, "shift_tongue_tip", U::MW, true, M::Translate, kRight, {6, 1}},
    {44, "raise_tongue_tip", U::MNS, true, M::Translate, kUp, {6, 1}},
    {45, "thrust_tongue_tip", U::MW, true, M::Translate, kForward, {6, 1}},
    {46, "raise_tongue", U::MNS, true, M::Translate, kUp, {6, 2}},
    {47, "tongue_roll", U::AU, false, M::Rotate, kForward, {6, 3}},
    {48, "head_pitch", U::AU, true, M::Rotate, kPitchAxis, {7, 1}},
    {49, "head_yaw", U::AU, true, M::Rotate, kYawAxis, {7, 1}},
    {50, "head_roll", U::AU, true, M::Rotate, kRollAxis, {7, 1}},
    {51, "lower_t_midlip_o", U::MNS, true, M::Translate, kDown, {8, 1}},
    {52, "raise_b_midlip_o", U::MNS, true, M::Translate, kUp, {8, 2}},
    {53, "stretch_l_cornerlip_o", U::MW, true, M::Translate, kLeft, {8, 3}},
    {54, "stretch_r_cornerlip_o", U::MW, true, M::Translate, kRight, {8, 4}},
    {55, "lower_t_lip_lm_o", U::MNS, true, M::Translate, kDown, {8, 5}},
    {56, "lower_t_lip_rm_o", U::MNS, true, M::Translate, kDown, {8, 6}},
    {57, "raise_b_lip_lm_o", U::MNS, true, M::Translate, kUp, {8, 7}},
    {58, "raise_b_lip_rm_o", U::MNS, true, M::Translate, kUp, {8, 8}},
    {59, "raise_l_cornerlip_o", U::MNS, true, M::Translate, kUp, {8, 3}},
    {60, "raise_r_cornerlip_o", U::MNS, true, M::Translate, kUp, {8, 4}},
    {61, "stretch_l_nose", U::ENS, true, M::Translate, kLeft, {9, 1}},
    {62, "stretch_r_nose", U::ENS, true, M::Translate, kRight, {9, 2}},
    {63, "raise_nose", U::ENS, true, M::Translate, kUp, {9, 3}},
    {64, "bend_nose", U::ENS, true, M::Translate, kRight, {9, 3}},
    {65, "raise_l_ear", U::ENS, true, M::Translate, kUp, {10, 1}},
    {66, "raise_r_ear", U::ENS, true, M::Translate, kUp, {10, 2}},
    {67, "pull_l_ear", U::ENS, true, M::Translate, kLeft, {10, 3}},
    {68, "pull_r_ear", U::ENS, true, M::Translate, kRight, {10, 4}},
}};

}  // namespace

const std::array<FapInfo, kFapCount>& faps() { return kFaps; }

std::string_view toString(FapUnit u) {
  switch (u) {
    case U::None: return "-";
    case U::MNS: return "MNS";
    case U::MW: return "MW";
    case U::ENS: return "ENS";
    case U::ES: return "ES";
    case U::IRISD: return "IRISD";
    case U::AU: return "AU";
  }
  return "?";
}

}  // namespace facestyler
