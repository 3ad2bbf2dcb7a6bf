#pragma once
// How a long laboratory run talks to whoever started it: progress reports and a way to stop it.
// Both are polled between chunks of a few thousand steps, on the run's own thread.

#include <functional>
#include <string>

namespace graincal::lab {

struct Progress {
    std::string phase;          ///< "packing", "isotropic 100 kPa", "shear 100 kPa", "stage 64 kPa"
    double fraction = 0.0;      ///< of the whole run, 0–1
    double axialStrain = -1.0;  ///< while shearing, otherwise < 0
};

struct RunControl {
    std::function<void(const Progress&)> progress;
    std::function<bool()> cancelled;

    void report(const Progress& p) const {
        if (progress) progress(p);
    }
    bool stopRequested() const { return cancelled && cancelled(); }
};

}  // namespace graincal::lab
