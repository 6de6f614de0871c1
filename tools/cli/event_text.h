// The pipeline's events (algorithms/pipeline/events.h) in words, for the
// notes on stderr and in the report, and as JSON for the report's "events".
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "algorithms/pipeline/events.h"

namespace hexgap::cli {

// One line, no trailing newline.
std::string event_sentence(const Event& event);
std::vector<std::string> event_sentences(const std::vector<Event>& events);
// {"kind": "steiner_retry", "steiner_points": 3, ..., "texts": [...]} (texts only when there are some).
nlohmann::json event_json(const Event& event);

}  // namespace hexgap::cli
