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
        int max_nodes = 400;   // states evaluated
        double max_ms = 3.5;   // thread CPU time (the whole think must stay well inside 5 ms)
    };
    struct Result {
        std::vector<Action> path;  // empty: nothing found
        double value = -1e9;
        int nodes = 0;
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
