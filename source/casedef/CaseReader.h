#pragma once
// Reads and validates a DualSPHysics-style case XML (a _Def.xml or a resolved case) into the case
// model. Strict: an unknown element, attribute or parameter key is an error naming it and its
// line; elements whose name starts with '_' are disabled (ignored, DualSPHysics convention), and
// 'comment'/'units_comment' attributes are accepted everywhere.
#include <string>

#include "casedef/CaseDef.h"

namespace blocksph::casedef {

/// Throws InputError on any problem (file missing, malformed XML, unknown element or key, wrong
/// type, impossible value), with file:line, the element, the problem and what was expected.
CaseDef readCase(const std::string& xmlFile);

/// Checks that need the generated particles: every floating and every link names an mkbound
/// that has particles. Throws InputError at the offending element's location.
void checkMksHaveParticles(const CaseDef& c, const std::vector<int>& mkboundsWithParticles);

}  // namespace blocksph::casedef
