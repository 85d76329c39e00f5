#pragma once
// The backend constructors behind makeBackend.
#include <memory>

#include "grab_tamp/fm/fm_backend.h"

namespace grab_tamp::fm {

std::unique_ptr<FmBackend> makeOfflineBackend(const FmSettings& settings, const core::PredicateRegistry& predicates);
std::unique_ptr<FmBackend> makeOpenAiBackend(const FmSettings& settings, const core::PredicateRegistry& predicates);

}  // namespace grab_tamp::fm
