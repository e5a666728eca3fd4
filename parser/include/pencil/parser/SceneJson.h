#pragma once
// Machine-readable and human views of a parsed Scene (for `pencil parse`).
#include "pencil/parser/Scene.h"

#include <iosfwd>

namespace pencil {

void writeSceneJson(std::ostream& out, const Scene& scene);
void writeSceneSummary(std::ostream& out, const Scene& scene);

} // namespace pencil
