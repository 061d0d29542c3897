/* See enum_arguments.c. */
#ifndef LWR_FUZZ_ENUM_ARGUMENTS_H
#define LWR_FUZZ_ENUM_ARGUMENTS_H

#include "fmi2/fmi2.h"

#ifdef __cplusplus
extern "C" {
#endif

fmi2Component lwr_fuzz_instantiate(fmi2String name, int type, fmi2String guid, fmi2String location,
                                   const fmi2CallbackFunctions* functions, fmi2Boolean visible,
                                   fmi2Boolean logging_on);
fmi2Status lwr_fuzz_get_status(fmi2Component c, int kind, fmi2Status* value);
fmi2Status lwr_fuzz_get_real_status(fmi2Component c, int kind, fmi2Real* value);
fmi2Status lwr_fuzz_get_integer_status(fmi2Component c, int kind, fmi2Integer* value);
fmi2Status lwr_fuzz_get_boolean_status(fmi2Component c, int kind, fmi2Boolean* value);
fmi2Status lwr_fuzz_get_string_status(fmi2Component c, int kind, fmi2String* value);

#ifdef __cplusplus
}
#endif

#endif
