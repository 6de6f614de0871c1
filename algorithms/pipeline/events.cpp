#include "algorithms/pipeline/events.h"

#include "kernel/check.h"

namespace hexgap {

const char* event_kind_name(EventKind kind) {
  switch (kind) {
    case EventKind::InputWarning:
      return "input_warning";
    case EventKind::DefaultHexSize:
      return "default_hex_size";
    case EventKind::DefaultHexSizeFloor:
      return "default_hex_size_floor";
    case EventKind::NoParameterization:
      return "no_parameterization";
    case EventKind::ParameterizationReordered:
      return "parameterization_reordered";
    case EventKind::AxisParameterization:
      return "axis_parameterization";
    case EventKind::GlobalParameterization:
      return "global_parameterization";
    case EventKind::PgpParameterization:
      return "pgp_parameterization";
    case EventKind::IntegerGridParameterization:
      return "integer_grid_parameterization";
    case EventKind::SteinerRetry:
      return "steiner_retry";
    case EventKind::FlatTetRetry:
      return "flat_tet_retry";
    case EventKind::RecombinationAbandoned:
      return "recombination_abandoned";
    case EventKind::PlainTetgenFill:
      return "plain_tetgen_fill";
    case EventKind::RecombinationFallback:
      return "recombination_fallback";
    case EventKind::Recombination:
      return "recombination";
    case EventKind::ConformingRecombination:
      return "conforming_recombination";
    case EventKind::ConformingPyramids:
      return "conforming_pyramids";
    case EventKind::PairedPyramids:
      return "paired_pyramids";
    case EventKind::HybridInterfaces:
      return "hybrid_interfaces";
    case EventKind::PushRetracted:
      return "push_retracted";
    case EventKind::QuadDominantBoundaryUsed:
      return "quad_dominant_boundary_used";
    case EventKind::InputBoundaryKept:
      return "input_boundary_kept";
    case EventKind::InputBoundarySkipped:
      return "input_boundary_skipped";
    case EventKind::QuadDominantBoundaryFailed:
      return "quad_dominant_boundary_failed";
    case EventKind::BaselineKept:
      return "baseline_kept";
    case EventKind::CandidatesInSequence:
      return "candidates_in_sequence";
    case EventKind::AutoChoice:
      return "auto_choice";
    case EventKind::FeatureCurves:
      return "feature_curves";
  }
  return "unknown";
}

double Event::number(std::string_view name) const {
  for (const auto& [n, v] : numbers)
    if (n == name) return v;
  HEXGAP_CHECK_MSG(false, std::string("event ") + event_kind_name(kind) + " has no number '" + std::string(name) + "'");
  return 0;
}

}  // namespace hexgap
