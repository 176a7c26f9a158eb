// The window's question about a crashed window's edits (view/window_recovery.h): a modal with Restore
// and Discard, or only Discard when the edits cannot be restored.
#pragma once

#include "view/window_recovery.h"

namespace sylva {

enum class RecoveryAnswer { None, Restore, Discard };

RecoveryAnswer drawRecoveryPrompt(const FoundRecovery& found);

} // namespace sylva
