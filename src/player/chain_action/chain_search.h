#pragma once

#include <memory>
#include <vector>

#include "chain_action/field_evaluator.h"
#include "chain_action/generators.h"

namespace ss2d::chain {

// Best-first search over action chains: the most valuable state found so far is expanded
// next, by every generator, until the depth, node or time budget runs out; the best chain ever
// evaluated wins and its first action is the one to execute.
class ChainSearch {
  public:
    struct Options {
        int max_depth = 3;
        int max_nodes = 400;  // states evaluated
        // Reach estimates (Context::work), the deterministic budget: ~12k per ms here.
        long max_work = 40000;
        // Thread CPU time, a safety net only: a search stopped by it decides differently in
        // a replay of the same game.
        double max_ms = 30.0;
    };
    struct Result {
        std::vector<Action> path;  // empty: nothing found
        double value = -1e9;
        int nodes = 0;
        long work = 0;
        double elapsed_ms = 0.0;
    };

    ChainSearch(std::vector<std::unique_ptr<Generator>> generators, FieldEvaluator evaluator,
                Options options);
    ChainSearch();  // the default generators, evaluator and budget

    Result search(const State& root, const Context& ctx) const;

  private:
    std::vector<std::unique_ptr<Generator>> generators_;
    FieldEvaluator evaluator_;
    Options options_;
};

}  // namespace ss2d::chain
