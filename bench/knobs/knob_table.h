#pragma once
// The accuracy knobs of the style `quality:` section (docs/style-format.md) and the settings
// bench/knobs measures, as one table: adding a knob is adding a row.
#include <string>
#include <vector>

namespace bench {

struct KnobSetting {
  std::string label;                   // "approx d=3", "64"
  std::vector<std::string> overrides;  // "key=value" applied over the style's quality section
};

struct Knob {
  std::string name;    // "acos"
  std::string trades;  // what it trades, one line for the report
  std::vector<KnobSetting> settings;
};

const std::vector<Knob>& knob_table();

}  // namespace bench
