#include "flail/sim/scenario.hpp"

#include <fmt/format.h>

#include "flail/core/error.hpp"

namespace flail {

const char* member_damping_name(MemberDamping m) {
  switch (m) {
    case MemberDamping::contact_point:
      return "contact_point";
    case MemberDamping::body:
      return "body";
    case MemberDamping::shared:
      return "shared";
  }
  return "contact_point";
}

MemberDamping member_damping_from(const std::string& name) {
  if (name == "contact_point") return MemberDamping::contact_point;
  if (name == "body") return MemberDamping::body;
  if (name == "shared") return MemberDamping::shared;
  throw InputError(fmt::format("contact.member_damping: '{}'; expected contact_point, body or shared", name));
}

}  // namespace flail
