#pragma once
// `avt study qmap|motion`: what an agent has learnt (paper §V-B); `avt study gains`: the
// PBVS gain study on the training targets.
#include <CLI/CLI.hpp>

#include "app/study/gain_study.h"
#include "app/study/motion_study.h"
#include "app/study/qmap_study.h"

namespace avt {

struct StudyOptions {
  QmapStudyOptions qmap;
  MotionStudyOptions motion;
  GainStudyOptions gains;
  std::vector<std::string> motion_patterns;  // --patterns, names of the Fig. 16 patterns
};

void add_study_command(CLI::App& app, StudyOptions& options);
// Runs the chosen study (the parsed `app` says which).
int study_command(const CLI::App& app, const StudyOptions& options);

}  // namespace avt
