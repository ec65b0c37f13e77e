#pragma once

#include <pugixml.hpp>
#include <string>

namespace hypark {

/// The number in attribute `attr` of `node`, or `fallback` when the attribute
/// is absent. Throws SumoInputError "FILE: <element id="..."> attribute
/// attr="text" is not a finite number" for anything else.
double xmlNumber(const pugi::xml_node& node, const char* attr, double fallback, const std::string& file);

}  // namespace hypark
