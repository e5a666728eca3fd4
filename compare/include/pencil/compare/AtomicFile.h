#pragma once
// Files written so that a reader (or a crash) never sees a partial one: the content goes to a
// temporary file in the destination folder, which is then renamed over the destination.
#include <functional>
#include <string>

namespace pencil {

// Calls write(temporaryPath), then renames that file to `path`. If write throws, the temporary
// file is removed and the exception propagates; a failing rename throws ImageError.
void writeFileAtomically(const std::string& path, const std::function<void(const std::string&)>& write);

// Writes text (a report) atomically.
void writeTextFileAtomically(const std::string& path, const std::string& text);

} // namespace pencil
