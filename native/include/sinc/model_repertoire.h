// The repertoire check against a model's word vectors (sinc/repertoire.h).
#pragma once
#include <string>

#include "sinc/model.h"
#include "sinc/repertoire.h"

namespace sinc {

// Words of a text that no action of the training data uses (dataset_action_phrases) nor a close
// synonym, and the nearest actions it knows, with the model's word vectors.
RepertoireCheck repertoire_check(const Model& model, const std::string& text);

}  // namespace sinc
