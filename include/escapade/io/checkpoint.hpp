#pragma once
// The checkpoint of a long run, any command's: a head naming the command, the version and the
// settings (a resume must match them all), and the work it holds. The trial form (escape_mc's)
// lists the trials finished and where each of the others stands (fresh, or stopped at a section
// crossing with its periods and state, to be resumed bit for bit).
#include "escapade/core/mc/trial.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace escapade {

// {"checkpoint": command, "version", "settings"}: the head every checkpoint starts with.
nlohmann::json checkpoint_head(const std::string& command, const nlohmann::json& settings);

// The checkpoint with its "checksum" (64-bit FNV-1a of the rest, compactly dumped, in hex): a
// damaged file (a flipped bit, a cut, an edit) is refused on resume rather than resumed wrongly.
nlohmann::json sealed(nlohmann::json checkpoint);

// std::invalid_argument naming `source` unless the checkpoint is `command`'s, made by this version
// (another version's is named as such), whole (its checksum matches its content) and made with these
// settings (the first difference named).
void check_checkpoint(const nlohmann::json& checkpoint, const std::string& command, const nlohmann::json& settings,
                      const std::string& source);

// The head with the trials finished and those still to run.
nlohmann::json trial_checkpoint_json(const std::string& command, const nlohmann::json& settings,
                                     const std::vector<TrialResult>& finished, const std::vector<TrialStart>& pending);
// Reads one back after check_checkpoint; std::invalid_argument naming `source` when it is damaged:
// every trial of the settings (keys trials, first_trial, periods) exactly once, finished or
// pending, each with an outcome and periods the horizon allows and a finite state of `dim`
// components (or none).
void read_trial_checkpoint(const nlohmann::json& checkpoint, const std::string& command, const nlohmann::json& settings,
                           const std::string& source, int dim, std::vector<TrialResult>& finished,
                           std::vector<TrialStart>& pending);

}  // namespace escapade
