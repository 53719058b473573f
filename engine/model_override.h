// Model values from the command line: `--set model.PATH=VALUE` changes one field of
// the loaded model, named as the model file writes it (docs/model_reference.md):
// `model.gravity_mps2=9.7`, `model.body.mass_kg=25`, or for a leg
// `model.legs.back.spring.pretension_n=150` (a pair's name sets both its legs). The
// changed model is checked as a loaded one is, with the same bounds.
#pragma once

#include <string>

#include "engine/model.h"
#include "engine/param.h"

namespace scout {

constexpr const char* kModelPrefix = "model.";

// Sets `path` (without the "model." prefix) to `value`. Throws ModelError naming the
// path when no such field exists, the value has the wrong kind, or it breaks a bound.
void set_model_value(Model& model, const std::string& path, const ParamValue& value);

}  // namespace scout
