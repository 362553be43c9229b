#include "chain_action/chain_search.h"

#include <time.h>

#include <queue>

namespace ss2d::chain {

namespace {
double threadMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

struct Node {
    State state;
    std::vector<Action> path;
    double value;
};
}  // namespace

ChainSearch::ChainSearch(std::vector<std::unique_ptr<Generator>> generators,
                         FieldEvaluator evaluator, Options options)
    : generators_(std::move(generators)), evaluator_(evaluator), options_(options) {}

ChainSearch::ChainSearch() : ChainSearch(defaultGenerators(), FieldEvaluator(), Options()) {}

ChainSearch::Result ChainSearch::search(const State& root, const Context& ctx) const {
    const double start = threadMs();
    Result best;
    auto cmp = [](const Node& a, const Node& b) { return a.value < b.value; };
    std::priority_queue<Node, std::vector<Node>, decltype(cmp)> open(cmp);
    open.push({root, {}, evaluator_.evaluate(root, {}, ctx)});
    std::vector<Candidate> candidates;
    const long work0 = ctx.work();
    while (!open.empty() && best.nodes < options_.max_nodes) {
        if (ctx.work() - work0 > options_.max_work) break;
        if (threadMs() - start > options_.max_ms) break;
        Node node = open.top();
        open.pop();
        // Terminal states (shots, lost balls) and full-depth chains are not expanded.
        if (node.state.holder == 0 || static_cast<int>(node.path.size()) >= options_.max_depth) {
            continue;
        }
        candidates.clear();
        for (const auto& g : generators_) g->generate(node.state, ctx, candidates);
        for (Candidate& c : candidates) {
            const bool move = c.action.kind != Kind::Shoot && c.action.kind != Kind::Clear &&
                              c.action.kind != Kind::Hold;
            if (node.path.empty() && move && c.action.safety_margin < ctx.firstMoveMargin()) {
                continue;
            }
            Node child{std::move(c.result), node.path, 0.0};
            // The one-kick limits are the root's ball position's.
            child.state.one_kick = false;
            child.state.kick_speed_known = false;
            child.path.push_back(c.action);
            child.value = evaluator_.evaluate(child.state, child.path, ctx);
            ++best.nodes;
            if (child.value > best.value) {
                best.value = child.value;
                best.path = child.path;
            }
            // Holding again changes nothing: don't chain it.
            if (c.action.kind != Kind::Hold) open.push(std::move(child));
        }
    }
    best.elapsed_ms = threadMs() - start;
    best.work = ctx.work() - work0;
    return best;
}

}  // namespace ss2d::chain
