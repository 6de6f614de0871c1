#include "tools/cli/event_text.h"

#include <cstdio>

namespace hexgap::cli {
namespace {

// A count, as an integer.
std::string count(const Event& e, const char* name) { return std::to_string(static_cast<long long>(e.number(name))); }
std::size_t size(const Event& e, const char* name) { return static_cast<std::size_t>(e.number(name)); }
const std::string& text(const Event& e, std::size_t i) {
  static const std::string none = "(no reason given)";
  return i < e.texts.size() ? e.texts[i] : none;
}

template <class... Args>
std::string format(const char* pattern, Args... args) {
  char line[400];
  std::snprintf(line, sizeof line, pattern, args...);
  return line;
}

std::string parameterization_sentence(const Event& e) {
  switch (e.kind) {
    case EventKind::AxisParameterization:
      return "parameterization: axis-aligned (analytic, whole cells across the bounding box), hex edge " +
             std::to_string(e.number("hex_size"));
    case EventKind::GlobalParameterization:
      return format(
          "parameterization: integer-grid map of one frame, the boundary's dominant one (axes %.3f %.3f %.3f / "
          "%.3f %.3f %.3f), hex edge %g: one chart, %zu boundary patches (normals within %g degrees of an axis) "
          "%g cells beyond integer isovalues, %zu tets inverted or flat",
          e.number("axis0_x"), e.number("axis0_y"), e.number("axis0_z"), e.number("axis1_x"), e.number("axis1_y"),
          e.number("axis1_z"), e.number("hex_size"), size(e, "patches"), e.number("patch_angle"),
          e.number("patch_inset"), size(e, "invalid_tets"));
    case EventKind::PgpParameterization:
      return format(
          "parameterization: PGP3D (%s), hex edge %g; %zu boundary phases fixed; triangle curl %.3g -> %.3g cells "
          "(rms); %zu tets invalid (%zu where the phases disagree, %zu with matchings that do not compose); %zu faces "
          "cut (phase slips)",
          e.number("curl_corrected") != 0 ? "curl corrected by the integer-grid map" : "no curl correction",
          e.number("hex_size"), size(e, "fixed_phases"), e.number("curl_rms_before"), e.number("curl_rms_after"),
          size(e, "invalid_tets"), size(e, "weak_tets"), size(e, "inconsistent_tets"), size(e, "cut_faces"));
    case EventKind::IntegerGridParameterization:
      return "parameterization: frame-aligned integer-grid map (CubeCover-style, each seam sheet glued by one "
             "translation), hex edge " +
             std::to_string(e.number("hex_size")) + "; " + count(e, "seams_glued") + " of " + count(e, "seam_faces") +
             " seam faces glued by integer grid maps, " + count(e, "periods_glued") + " of " +
             count(e, "period_faces") + " period faces by integer translations; " + count(e, "singular_edges") +
             " singular edges; facets on them flagged invalid, and inverted tets (" + count(e, "invalid_tets") + ")" +
             (e.number("untangle_inverted_before") > 0
                  ? "; untangling took the tets the last fit inverted from " + count(e, "untangle_inverted_before") +
                        " to " + count(e, "untangle_inverted_after")
                  : std::string());
    default:
      return "";
  }
}

std::string fill_sentence(const Event& e) {
  switch (e.kind) {
    case EventKind::SteinerRetry:
      return "TetGen put " + count(e, "steiner_points") + " Steiner point(s) on the void's boundary; the " +
             count(e, "hexes_dropped") + " hexes around them were given back to the void and it was filled again";
    case EventKind::FlatTetRetry:
      return "the fill had tets flat to rounding at " + count(e, "corners") + " hex corner(s) and " +
             count(e, "quad_tets") + " tet(s) on a hex quad's four corners; the " + count(e, "hexes_dropped") +
             " hexes there were given back to the void and it was filled again";
    case EventKind::RecombinationAbandoned:
      return "--fill recombine: " + text(e, 0) + "; the void was filled by TetGen alone";
    case EventKind::PlainTetgenFill:
      return "TetGen with quality refinement failed on the void; it was filled without refinement (-pY)";
    case EventKind::RecombinationFallback:
      return "--fill recombine: " + text(e, 0);
    case EventKind::Recombination:
      return format(
          "--fill recombine: %zu lattice points (%zu of them inside the void; %zu seeds%s), %zu hex candidates, %zu "
          "hexes recombined from void tets (refused: %zu not tiled by their tets, %zu shape, %zu boundary, %zu "
          "conflicts)",
          size(e, "lattice_points"), size(e, "lattice_points_used"), size(e, "seeds"),
          e.number("capped") != 0 ? ", budget reached" : "", size(e, "candidates"), size(e, "hexes"),
          size(e, "refused_tiling"), size(e, "refused_shape"), size(e, "refused_boundary"),
          size(e, "refused_conflict"));
    case EventKind::ConformingRecombination:
      return "--fill recombine --conforming: " + count(e, "hexes") + " recombined hexes kept, " +
             count(e, "given_back") + " given back to the void so that it stays a valid boundary";
    case EventKind::ConformingPyramids:
      return "--conforming: " + count(e, "pyramids") + " pyramids on the hex faces of the void; " +
             count(e, "hybrid_quads") + " quads left hybrid (no safe pyramid)";
    case EventKind::PairedPyramids:
      return count(e, "pairs") +
             " pairs of void tets on a hybrid quad closed a pyramid on it and became one (its face now matches)";
    case EventKind::HybridInterfaces:
      return count(e, "quads") +
             " hex quads face two void triangles (hybrid interface; volume between their two triangulations " +
             std::to_string(e.number("warp_volume")) + ")";
    default:
      return "";
  }
}

std::string push_retracted_sentence(const Event& e) {
  std::string s = "with the outer hexes pushed towards the boundary: " + text(e, 0);
  if (e.texts.size() > 1) s += "; and a quarter cell from it: " + text(e, 1);
  return s + (e.number("wider_kept") != 0 ? "; hexes extracted again with the push stopping a quarter cell from it"
                                          : "; hexes extracted again without the push");
}

std::string auto_choice_sentence(const Event& e) {
  std::string line = "--param auto, share of the volume in hexes (of the boundary's area in quads):";
  // Per candidate: its two shares.
  const std::size_t n = e.texts.empty() ? 0 : e.texts.size() - 1;
  for (std::size_t k = 0; k < n && 2 * k + 1 < e.numbers.size(); ++k)
    line += format("%s %s %.1f%% (%.1f%%)", k ? "," : "", e.texts[k].c_str(), 100 * e.numbers[2 * k].second,
                   100 * e.numbers[2 * k + 1].second);
  return line + "; kept the " + text(e, n) + " one";
}

std::string run_sentence(const Event& e) {
  switch (e.kind) {
    case EventKind::InputWarning:
      return text(e, 0) + ": " + text(e, 1);
    case EventKind::DefaultHexSize:
      return format(
          "hex edge %.6g, the default: the edge of %.0f cubes holding the volume (%.3g%% of the bounding-box "
          "diagonal)",
          e.number("hex_size"), e.number("cubes"), e.number("percent_of_diagonal"));
    case EventKind::DefaultHexSizeFloor:
      return format(
          "hex edge %.6g, the default's floor: %.3g%% of the bounding-box diagonal (%.0f cubes of that edge would "
          "hold more than the volume)",
          e.number("hex_size"), e.number("floor_percent"), e.number("cubes"));
    case EventKind::NoParameterization:
      return "no parameterization (--param none): the output is the guaranteed tetrahedral baseline, 0% of the "
             "volume in hexes";
    case EventKind::ParameterizationReordered:
      return "the parameterization's corners were re-ordered with the flipped tets";
    case EventKind::PushRetracted:
      return push_retracted_sentence(e);
    case EventKind::QuadDominantBoundaryUsed:
      return "boundary: quad-dominant (" + count(e, "quads") + " quads, " + count(e, "triangles") +
             " triangles), certified within " + std::to_string(e.number("hausdorff")) +
             " of the input boundary (Hausdorff)";
    case EventKind::InputBoundaryKept:
      return format(
          "the quad-dominant boundary gave %.1f%% of the volume in hexes and %.1f%% of the boundary in quads, "
          "the input boundary %.1f%% and %.1f%%: kept the latter (boundary = input)",
          100 * e.number("quad_hex_share"), 100 * e.number("quad_boundary_share"), 100 * e.number("input_hex_share"),
          100 * e.number("input_boundary_share"));
    case EventKind::CandidatesInSequence:
      return format(
          "%.0f tets (%.0f or more): auto's candidates ran one after another, not side by side, so that the peak "
          "memory is one candidate's",
          e.number("tets"), e.number("limit"));
    case EventKind::InputBoundarySkipped:
      return format(
          "the quad-dominant boundary's output scored %.3f (hexes plus half the boundary's quads): hexes inside the "
          "input boundary, whose score is at most 1, were not extracted to compare",
          e.number("score"));
    case EventKind::QuadDominantBoundaryFailed:
      return text(e, 0) + "; hexes are extracted inside the input boundary instead (hexes touching it are dropped)";
    case EventKind::BaselineKept:
      return text(e, 0) + ": the output is the tetrahedral baseline, 0% of the volume in hexes";
    case EventKind::AutoChoice:
      return auto_choice_sentence(e);
    case EventKind::FeatureCurves:
      return format("feature curves (%s): %zu of %zu followed by hex edges, %.1f%% of their length",
                    e.number("tagged") != 0 ? "tagged" : "sharp edges", size(e, "curves_followed"), size(e, "curves"),
                    e.number("length_followed_percent"));
    default:
      return "";
  }
}

}  // namespace

std::string event_sentence(const Event& e) {
  for (auto words : {parameterization_sentence, fill_sentence, run_sentence}) {
    std::string s = words(e);
    if (!s.empty()) return s;
  }
  return event_kind_name(e.kind);
}

std::vector<std::string> event_sentences(const std::vector<Event>& events) {
  std::vector<std::string> out;
  for (const Event& e : events) out.push_back(event_sentence(e));
  return out;
}

nlohmann::json event_json(const Event& e) {
  nlohmann::json j = {{"kind", event_kind_name(e.kind)}};
  for (const auto& [name, value] : e.numbers) {
    // AutoChoice repeats its two names, once per candidate: a list then.
    if (j.contains(name)) {
      if (!j[name].is_array()) j[name] = nlohmann::json::array({j[name]});
      j[name].push_back(value);
    } else {
      j[name] = value;
    }
  }
  if (!e.texts.empty()) j["texts"] = e.texts;
  return j;
}

}  // namespace hexgap::cli
