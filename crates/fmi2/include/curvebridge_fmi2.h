/* curvebridge FMI 2.0 co-simulation exports.
 * GENERATED from crates/fmi2/src/types.rs by curvebridge_fmi2::header::c_header();
 * do not edit (the test `header_matches_types_and_official_headers` regenerates and
 * compiles it against the official FMI 2.0 headers). */
#ifndef CURVEBRIDGE_FMI2_H
#define CURVEBRIDGE_FMI2_H

#include <stddef.h>
#include "fmi2FunctionTypes.h"

char const* fmi2GetTypesPlatform(void);
char const* fmi2GetVersion(void);
fmi2Status fmi2SetDebugLogging(void*, int, size_t, char const* const*);
void* fmi2Instantiate(char const*, fmi2Type, char const*, char const*, fmi2CallbackFunctions const*, int, int);
void fmi2FreeInstance(void*);
fmi2Status fmi2SetupExperiment(void*, int, double, double, int, double);
fmi2Status fmi2EnterInitializationMode(void*);
fmi2Status fmi2ExitInitializationMode(void*);
fmi2Status fmi2Terminate(void*);
fmi2Status fmi2Reset(void*);
fmi2Status fmi2GetReal(void*, unsigned int const*, size_t, double*);
fmi2Status fmi2GetInteger(void*, unsigned int const*, size_t, int*);
fmi2Status fmi2GetBoolean(void*, unsigned int const*, size_t, int*);
fmi2Status fmi2GetString(void*, unsigned int const*, size_t, char const**);
fmi2Status fmi2SetReal(void*, unsigned int const*, size_t, double const*);
fmi2Status fmi2SetInteger(void*, unsigned int const*, size_t, int const*);
fmi2Status fmi2SetBoolean(void*, unsigned int const*, size_t, int const*);
fmi2Status fmi2SetString(void*, unsigned int const*, size_t, char const* const*);
fmi2Status fmi2GetFMUstate(void*, void**);
fmi2Status fmi2SetFMUstate(void*, void*);
fmi2Status fmi2FreeFMUstate(void*, void**);
fmi2Status fmi2SerializedFMUstateSize(void*, void*, size_t*);
fmi2Status fmi2SerializeFMUstate(void*, void*, char*, size_t);
fmi2Status fmi2DeSerializeFMUstate(void*, char const*, size_t, void**);
fmi2Status fmi2GetDirectionalDerivative(void*, unsigned int const*, size_t, unsigned int const*, size_t, double const*, double*);
fmi2Status fmi2SetRealInputDerivatives(void*, unsigned int const*, size_t, int const*, double const*);
fmi2Status fmi2GetRealOutputDerivatives(void*, unsigned int const*, size_t, int const*, double*);
fmi2Status fmi2DoStep(void*, double, double, int);
fmi2Status fmi2CancelStep(void*);
fmi2Status fmi2GetStatus(void*, fmi2StatusKind, fmi2Status*);
fmi2Status fmi2GetRealStatus(void*, fmi2StatusKind, double*);
fmi2Status fmi2GetIntegerStatus(void*, fmi2StatusKind, int*);
fmi2Status fmi2GetBooleanStatus(void*, fmi2StatusKind, int*);
fmi2Status fmi2GetStringStatus(void*, fmi2StatusKind, char const**);

/* Layout of the C types as Rust defines them. */
_Static_assert(sizeof(fmi2CallbackFunctions) == 40, "fmi2CallbackFunctions size");
_Static_assert(offsetof(fmi2CallbackFunctions, logger) == 0, "logger offset");
_Static_assert(offsetof(fmi2CallbackFunctions, allocateMemory) == 8, "allocateMemory offset");
_Static_assert(offsetof(fmi2CallbackFunctions, freeMemory) == 16, "freeMemory offset");
_Static_assert(offsetof(fmi2CallbackFunctions, stepFinished) == 24, "stepFinished offset");
_Static_assert(offsetof(fmi2CallbackFunctions, componentEnvironment) == 32, "componentEnvironment offset");
_Static_assert(sizeof(fmi2Status) == 4, "fmi2Status size");
_Static_assert(sizeof(fmi2Type) == 4, "fmi2Type size");
_Static_assert(sizeof(fmi2StatusKind) == 4, "fmi2StatusKind size");
_Static_assert(fmi2OK == 0, "fmi2OK value");
_Static_assert(fmi2Warning == 1, "fmi2Warning value");
_Static_assert(fmi2Discard == 2, "fmi2Discard value");
_Static_assert(fmi2Error == 3, "fmi2Error value");
_Static_assert(fmi2Fatal == 4, "fmi2Fatal value");
_Static_assert(fmi2Pending == 5, "fmi2Pending value");
_Static_assert(fmi2CoSimulation == 1, "fmi2CoSimulation value");
_Static_assert(fmi2ModelExchange == 0, "fmi2ModelExchange value");
_Static_assert(fmi2DoStepStatus == 0, "fmi2DoStepStatus value");
_Static_assert(fmi2PendingStatus == 1, "fmi2PendingStatus value");
_Static_assert(fmi2LastSuccessfulTime == 2, "fmi2LastSuccessfulTime value");
_Static_assert(fmi2Terminated == 3, "fmi2Terminated value");

#endif /* CURVEBRIDGE_FMI2_H */
