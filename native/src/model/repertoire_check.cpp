// sinc/model_repertoire.h: one Repertoire per word-vector store, built on first use.
#include <map>
#include <mutex>

#include "model_impl.h"
#include "sinc/dataset_labels.h"
#include "sinc/model_repertoire.h"

namespace sinc {

RepertoireCheck repertoire_check(const Model& model, const std::string& text) {
  static std::mutex mutex;
  static std::map<const WordVectors*, std::shared_ptr<const Repertoire>> cache;
  const auto& vectors = model.impl().vectors;
  std::shared_ptr<const Repertoire> repertoire;
  {
    std::lock_guard<std::mutex> lock(mutex);
    auto& slot = cache[vectors.get()];
    if (!slot) slot = std::make_shared<Repertoire>(dataset_action_phrases(), vectors);
    repertoire = slot;
  }
  return repertoire->check(text);
}

}  // namespace sinc
