// A message the window shows for a few seconds at the bottom of the view (a refused edit, an autosave
// notice), whichever panel is open; a newer message replaces the one shown.
#pragma once

#include <string>

namespace sylva {

class StatusToast {
public:
    void show(std::string message, double now, double seconds = 5);
    void draw(double now) const;

private:
    std::string message_;
    double until_ = 0;
};

} // namespace sylva
