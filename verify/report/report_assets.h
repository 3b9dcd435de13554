// The page's inline style sheet and script (the page loads nothing from anywhere).
#pragma once

namespace tetreport {

extern const char* const kReportStyle;   // contents of <style>
extern const char* const kReportScript;  // contents of <script>

}  // namespace tetreport
