// The XML syntax's document constants, shared by the XML reader and writer.
#pragma once

#include <string_view>

namespace setplay::syntax {

inline constexpr std::string_view kNamespace = "urn:setplaytool:setplay";
inline constexpr std::string_view kFormatVersion = "1";

}  // namespace setplay::syntax
