#pragma once
// Progress of a long run on stderr: one line at most every second, rewritten in place on a
// terminal, appended otherwise (so a log file stays readable).

#include "graincal/lab/runner.hpp"

#include <unistd.h>
#include <chrono>
#include <cstdio>
#include <string>

namespace graincal::lab {

class ProgressPrinter {
  public:
    ProgressPrinter() : terminal_(isatty(fileno(stderr))) {}

    void operator()(const lab::LabProgress& p) {
        const auto now = std::chrono::steady_clock::now();
        if (p.phase == last_ && now - printed_ < std::chrono::seconds(1)) return;
        printed_ = now;
        last_ = p.phase;
        std::string line = "[" + format("%5.1f", p.percent) + " %] " + p.phase;
        if (p.axialStrain >= 0) line += "  axial strain " + format("%.4f", p.axialStrain);
        if (p.etaSeconds >= 0) line += "  ETA " + format("%.0f", p.etaSeconds) + " s";
        if (terminal_)
            std::fprintf(stderr, "\r%-78s", line.c_str());
        else
            std::fprintf(stderr, "%s\n", line.c_str());
        std::fflush(stderr);
    }

    void done() const {
        if (terminal_) std::fprintf(stderr, "\n");
    }

  private:
    static std::string format(const char* pattern, double v) {
        char buffer[64];
        std::snprintf(buffer, sizeof buffer, pattern, v);
        return buffer;
    }
    bool terminal_;
    std::string last_;
    std::chrono::steady_clock::time_point printed_{};
};

}  // namespace graincal::lab
