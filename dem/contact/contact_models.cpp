#include "dem/contact/contact_models.h"

#include "dem/common_names.h"

namespace dem {

const char *contact_model_keyword(ContactModel model) {
  return with_contact_model(model, [](auto m) { return decltype(m)::keyword; });
}

ContactModel contact_model_from_keyword(const std::string &keyword) {
  bool found = false;
  ContactModel model{};
  for_each_contact_model([&](auto m) {
    if (keyword == decltype(m)::keyword) {
      found = true;
      model = decltype(m)::model;
    }
  });
  if (!found)
    throw InputError("unknown contact model '" + keyword + "': must be one of " + contact_model_keywords(", "));
  return model;
}

std::string contact_model_keywords(const std::string &separator) {
  std::string out;
  for_each_contact_model([&](auto m) { out += (out.empty() ? "" : separator) + decltype(m)::keyword; });
  return out;
}

std::string contact_model_documentation() {
  std::string out;
  for_each_contact_model([&](auto m) {
    out += (out.empty() ? "" : "; ") + std::string(decltype(m)::keyword) + ": " + decltype(m)::documentation;
  });
  return out;
}

} // namespace dem
