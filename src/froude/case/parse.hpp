// The case layer: TOML case file -> validated CaseSpec, and CaseSpec -> TOML echo.
// Every problem is a CaseError whose `key` is the full key path ("numerics.cfl", "fluid[1].min",
// "wall[0].points[2]"); TOML syntax errors have an empty key and "file:line:column: ..." text.
// Parsing reads only; it never writes files.
#pragma once
#include <string>
#include <string_view>
#include <vector>

#include "froude/case/case.hpp"
#include "froude/case/enum_names.hpp"  // to_string(enum), enum_from_string, enum_names
#include "froude/core/error.hpp"

namespace froude {

// Parse a TOML case, apply overrides ("key.path=value", as from --set), validate, return the spec.
// Overrides are applied to the TOML tree before conversion, so they get the same checks as the
// file. The value of an override is read as a TOML value (0.02, [1.0, 2.0], "beeman", true); text
// that is not a TOML value is taken as a bare string (numerics.integrator=beeman).
CaseSpec parse_case_file(const std::string& path, const std::vector<std::string>& overrides = {});
CaseSpec parse_case_string(std::string_view toml_text, const std::vector<std::string>& overrides = {},
                           std::string_view source_name = "<string>");

// Check a spec (parsed or built in code): ranges, shapes, cross-checks. Throws CaseError naming the
// key path the value would have in a case file.
void validate_case(const CaseSpec& spec);

// Every input value (defaults included) as a TOML document; parse_case_string(case_to_toml(s))
// yields a spec equal to s (floats are written with round-trip precision). Unset optionals
// (h_swl, dt_max, fluid surface) are omitted; only the keys relevant to each shape are written.
std::string case_to_toml(const CaseSpec& spec);

}  // namespace froude
