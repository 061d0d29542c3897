#include "lwr/integrator/method.h"

namespace lwr::integrator {

std::string_view method_name(Method method) {
  switch (method) {
    case Method::cvode_bdf: return "cvode_bdf";
    case Method::cvode_adams: return "cvode_adams";
    case Method::arkode_erk: return "arkode_erk";
    case Method::arkode_dirk: return "arkode_dirk";
    case Method::rk4: return "rk4";
    case Method::euler: return "euler";
    case Method::ros34pw2: return "ros34pw2";
    case Method::ck45_ros34pw2: return "ck45_ros34pw2";
  }
  return "unknown";
}

std::optional<Method> method_from_name(std::string_view name) {
  for (Method method : kAllMethods)
    if (method_name(method) == name) return method;
  return std::nullopt;
}

std::optional<Method> method_from_int(int value) {
  for (Method method : kAllMethods)
    if (static_cast<int>(method) == value) return method;
  return std::nullopt;
}

bool is_adaptive(Method method) { return method != Method::rk4 && method != Method::euler; }

}  // namespace lwr::integrator
