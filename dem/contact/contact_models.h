#pragma once
// The one registration point of the contact models: for each, its ContactModel value, the
// keyword an input file names it by, a one-line documentation, the law type (with or without
// rolling resistance) and its critical time step.  The engine (DemSystem) dispatches through
// with_contact_law(); the app builds its `Contact law/Model` selection, documentation and
// parsing from contact_model_keywords(), contact_model_documentation() and
// contact_model_from_keyword().
//
// Adding a model: a ContactModel value (dem_settings.h), a struct like the two below, and its
// name in RegisteredContactModels.  Nothing else names it.
#include "dem/contact/contact_law.h"
#include "dem/system/dem_settings.h"
#include "dem/particles/material.h"
#include "dem/particles/particle_store.h"
#include "dem/system/time_step.h"

#include <stdexcept>
#include <string>

namespace dem {

struct HertzMindlinModel {
  static constexpr ContactModel model = ContactModel::hertz_mindlin;
  static constexpr const char *keyword = "hertz_mindlin";
  static constexpr const char *documentation =
      "F_n = 4/3 E* sqrt(R*) delta^3/2 with Mindlin no-slip tangential springs k_t = 8 G* a";
  template <class Rolling> using Law = WithRolling<HertzMindlinLaw, Rolling>;
  /// The Rayleigh time of the smallest, softest particle (s), and what it is called.
  static double critical_step(const ParticleStore &p, const MaterialTable &m) { return critical_step_hertz(p, m); }
  static constexpr const char *critical_step_name = "Rayleigh time";
};

struct LinearSpringDashpotModel {
  static constexpr ContactModel model = ContactModel::linear_spring_dashpot;
  static constexpr const char *keyword = "linear";
  static constexpr const char *documentation =
      "linear spring-dashpot with the constant stiffnesses k_n, k_t of the material pair (N/m)";
  template <class Rolling> using Law = WithRolling<LinearSpringDashpotLaw, Rolling>;
  /// sqrt(2 m_min / k_max) (s): two equal spheres oscillate with the reduced mass m/2.
  static double critical_step(const ParticleStore &p, const MaterialTable &m) { return critical_step_linear(p, m); }
  static constexpr const char *critical_step_name = "sqrt(2 m/k)";
};

template <class... Models> struct ContactModelList {};
using RegisteredContactModels = ContactModelList<HertzMindlinModel, LinearSpringDashpotModel>;

namespace detail {
template <class F, class M, class... Rest> decltype(auto) with_model(ContactModel model, F &f) {
  if constexpr (sizeof...(Rest) == 0) {
    if (model != M::model)
      throw std::logic_error("dem::with_contact_model: a ContactModel missing from RegisteredContactModels");
    return f(M{});
  } else {
    if (model == M::model)
      return f(M{});
    return with_model<F, Rest...>(model, f);
  }
}
template <class F, class... Models> decltype(auto) with_model(ContactModel model, F &f, ContactModelList<Models...>) {
  return with_model<F, Models...>(model, f);
}
template <class F, class... Models> void for_each_model(F &f, ContactModelList<Models...>) { (f(Models{}), ...); }
} // namespace detail

/// Calls f(Model{}) with the registration struct of `model` (HertzMindlinModel, ...) and returns
/// what it returns; every model's call must return the same type.  One branch per call: call it
/// once per force evaluation, never per contact.
template <class F> decltype(auto) with_contact_model(ContactModel model, F &&f) {
  return detail::with_model(model, f, RegisteredContactModels{});
}

/// Calls f(Model{}) for every registered model, in registration order.
template <class F> void for_each_contact_model(F &&f) { detail::for_each_model(f, RegisteredContactModels{}); }

/// Calls f(Law{}) with the contact law of `model`, with the rolling resistance part
/// ConstantTorqueRolling if `rolling`, else NoRolling (e.g. HertzMindlinLaw); as
/// with_contact_model.  DemSystem asks for rolling only when some pair has mu_r > 0.
template <class F> decltype(auto) with_contact_law(ContactModel model, bool rolling, F &&f) {
  return with_contact_model(model, [&](auto m) -> decltype(auto) {
    using M = decltype(m);
    if (rolling)
      return f(typename M::template Law<ConstantTorqueRolling>{});
    return f(typename M::template Law<NoRolling>{});
  });
}

/// The keyword of `model` ("hertz_mindlin", "linear").
const char *contact_model_keyword(ContactModel model);
/// The model named by `keyword`; an unknown keyword throws InputError listing the allowed ones.
ContactModel contact_model_from_keyword(const std::string &keyword);
/// The keywords in registration order, joined by `separator` ("hertz_mindlin|linear").
std::string contact_model_keywords(const std::string &separator);
/// "hertz_mindlin: <documentation>; linear: <documentation>".
std::string contact_model_documentation();

} // namespace dem
