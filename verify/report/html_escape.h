// Text from files (names, notes, reasons) made safe to place in HTML text and attributes.
#pragma once

#include <string>

namespace tetreport {

// & < > " ' become entities; bytes below 0x20 other than tab and newline become U+FFFD, so a
// binary file name cannot break the page.
std::string html_escape(const std::string& text);

}  // namespace tetreport
