/* Calls the FMU with enumeration arguments of any int value, as a C importer can: in C an
 * enum may hold any int, while in C++ loading an out-of-range enum value is undefined, so the
 * harness (C++) hands the raw int to these C functions. */
#include "fmi2/fmi2.h"

#include "enum_arguments.h"

fmi2Component lwr_fuzz_instantiate(fmi2String name, int type, fmi2String guid, fmi2String location,
                                   const fmi2CallbackFunctions* functions, fmi2Boolean visible,
                                   fmi2Boolean logging_on) {
  return fmi2Instantiate(name, (fmi2Type)type, guid, location, functions, visible, logging_on);
}

fmi2Status lwr_fuzz_get_status(fmi2Component c, int kind, fmi2Status* value) {
  return fmi2GetStatus(c, (fmi2StatusKind)kind, value);
}
fmi2Status lwr_fuzz_get_real_status(fmi2Component c, int kind, fmi2Real* value) {
  return fmi2GetRealStatus(c, (fmi2StatusKind)kind, value);
}
fmi2Status lwr_fuzz_get_integer_status(fmi2Component c, int kind, fmi2Integer* value) {
  return fmi2GetIntegerStatus(c, (fmi2StatusKind)kind, value);
}
fmi2Status lwr_fuzz_get_boolean_status(fmi2Component c, int kind, fmi2Boolean* value) {
  return fmi2GetBooleanStatus(c, (fmi2StatusKind)kind, value);
}
fmi2Status lwr_fuzz_get_string_status(fmi2Component c, int kind, fmi2String* value) {
  return fmi2GetStringStatus(c, (fmi2StatusKind)kind, value);
}
