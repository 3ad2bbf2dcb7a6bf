#pragma once
// Contact-law profiles: the tangential variant and the conventions of a DEM code people run, so
// that parameters calibrated here carry over to it. On the same grains and Hertz–Mindlin law the
// codes differ in
//   - the tangential spring (tangential_slider.hpp: total displacement or incremental force),
//   - the Coulomb slider (limit on the elastic or the total normal force; dashpot while sliding),
//   - the grain–wall contact (R* = r for a plane, r/2 where the wall is taken as a sphere),
//   - the tangential dashpot (from e_t, from e_n, or the normal one) and whether F_n may pull.
//
//   graincal  mindlin, limit on F_n,elastic with the dashpot inside it, walls R* = r, γ_t from
//             e_t, attraction kept (SPEC §1; LAMMPS' mindlin, src/GRANULAR/
//             gran_sub_mod_tangential.cpp, but with the elastic normal force in the limit).
//   yade      mindlin/force, limit μ|F_n| on the spring alone, no dashpot while sliding,
//             walls R* = r/2, γ_t from e_t (the betas graincal's material export writes),
//             F_n ≥ 0 with the normal dashpot that still rebounds at e_n, as Yade's `en`
//             (Yade 2023.02: Law2_ScGeom_MindlinPhys_Mindlin and
//             Ip2_FrictMat_FrictMat_MindlinPhys in pkg/dem/HertzMindlin.cpp; walls by
//             Ig2_Box_Sphere_ScGeom, pkg/dem/Ig2_Box_Sphere_ScGeom.cpp, radius1 = radius2 = r).
//   liggghts  mindlin (tangential_history), limit μ|F_n| on the spring alone, no dashpot while
//             sliding, walls R* = r (fix wall/gran), γ_t from e_n (one coefficient of
//             restitution), attraction kept (LIGGGHTS-PUBLIC: src/normal_model_hertz.h,
//             src/tangential_model_history.h).

#include "graincal/engine/contact_laws/contact.hpp"
#include "graincal/engine/contact_laws/tangential_slider.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace graincal {

struct ContactProfile {
    std::string name;
    TangentialModel tangentialModel;
    LawOptions
        options;  ///< clipAttractiveNormalForce: whether the code clips (or-ed with the user's)
    std::string follows;  ///< the code and its source files, for the documentation
};

/// graincal, yade, liggghts, in that order.
const std::vector<ContactProfile>& contactProfiles();
/// Throws std::invalid_argument listing the known names.
const ContactProfile& contactProfileNamed(std::string_view name);
std::vector<std::string> contactProfileNames();

}  // namespace graincal
