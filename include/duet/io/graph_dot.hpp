#pragma once

#include <string>
#include <vector>

#include "duet/task/plan.hpp"

/// Pictures of the manipulation task graph, like the paper's Fig. 1(d).
namespace duet::io {

/// The plan's task graph (Plan::graph) as Graphviz DOT text, deterministic for a given plan:
/// - a node per object, labelled with its name and its <R1, R2> state pair ("O1\n<B, B>",
///   states E, N, F, B), plus the chosen action ("grasp R1 @3": in step 3); targets are
///   green double-bordered boxes, other objects light blue; nodes acted on have a thick red
///   border;
/// - an arc per robot from a node to each object of its blocking set, labelled "R1"/"R2": a
///   single object is a plain (OR) arc; several objects form an AND arc that goes through a
///   small junction node labelled "AND"; arcs made Null by a loop are dashed grey ("R2 loop"),
///   as are arcs made Null because one of their objects can never go ("R2 N");
///   the arcs of the chosen actions are thick red.
/// `names[id]` names ObjectId id (missing names print as "#id").
std::string taskGraphToDot(const task::Plan& plan, const std::vector<std::string>& names);

/// Renders DOT text to an SVG file at `out_path` with Graphviz (`dot -Tsvg`, found on PATH).
/// The text goes through a private temporary file and dot is started with posix_spawn (no
/// shell); its output is redirected to `out_path`.
/// @throws duet::Error if dot cannot be started, exits with an error (its first stderr line is
///         quoted), or `out_path` cannot be written; a partial output file is removed.
void renderSvg(const std::string& dot_text, const std::string& out_path);

}  // namespace duet::io
