/* Compiled (not run) by tests/c_signatures.rs with -Werror: the generated fmi2_exports.h must
   agree with the official FMI 2.0 headers. Including both redeclares every function (an
   incompatible redeclaration is an error), and each export is assigned to its official
   function type. */
#include "fmi2Functions.h"
#include "fmi2_exports.h"

#define CHECK(name) name##TYPE *const check_##name = name;

CHECK(fmi2GetTypesPlatform)
CHECK(fmi2GetVersion)
CHECK(fmi2SetDebugLogging)
CHECK(fmi2Instantiate)
CHECK(fmi2FreeInstance)
CHECK(fmi2SetupExperiment)
CHECK(fmi2EnterInitializationMode)
CHECK(fmi2ExitInitializationMode)
CHECK(fmi2Terminate)
CHECK(fmi2Reset)
CHECK(fmi2GetReal)
CHECK(fmi2GetInteger)
CHECK(fmi2GetBoolean)
CHECK(fmi2GetString)
CHECK(fmi2SetReal)
CHECK(fmi2SetInteger)
CHECK(fmi2SetBoolean)
CHECK(fmi2SetString)
CHECK(fmi2GetFMUstate)
CHECK(fmi2SetFMUstate)
CHECK(fmi2FreeFMUstate)
CHECK(fmi2SerializedFMUstateSize)
CHECK(fmi2SerializeFMUstate)
CHECK(fmi2DeSerializeFMUstate)
CHECK(fmi2GetDirectionalDerivative)
CHECK(fmi2SetRealInputDerivatives)
CHECK(fmi2GetRealOutputDerivatives)
CHECK(fmi2DoStep)
CHECK(fmi2CancelStep)
CHECK(fmi2GetStatus)
CHECK(fmi2GetRealStatus)
CHECK(fmi2GetIntegerStatus)
CHECK(fmi2GetBooleanStatus)
CHECK(fmi2GetStringStatus)
