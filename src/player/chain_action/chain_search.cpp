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
    double priority;  // the order of expansion
};

// A state with one of us on the ball in their penalty area is expanded before any other: what
// it is worth is the shot that may follow, which only its expansion finds (a pass there that
// may fail scores below a hold by the corner flag until then).
constexpr double kTheirAreaFirst = 1000.0;
double expansionPriority(const Node& n) {
    const bool in_their_area =
        n.state.holder != 0 && ServerParam::inOurPenaltyArea(-n.state.ball.x, n.state.ball.y);
    return n.value + (in_their_area ? kTheirAreaFirst : 0.0);
}
}  // namespace

ChainSearch::ChainSearch(std::vector<std::unique_ptr<Generator>> generators,
                         FieldEvaluator evaluator, Options options)
    : generators_(std::move(generators)), evaluator_(evaluator), options_(options) {}

ChainSearch::ChainSearch() : ChainSearch(defaultGenerators(), FieldEvaluator(), Options()) {}

ChainSearch::Result ChainSearch::search(const State& root, const Context& ctx) const {
    const double start = threadMs();
    Result best;
    auto cmp = [](const Node& a, const Node& b) { return a.priority < b.priority; };
    std::priority_queue<Node, std::vector<Node>, decltype(cmp)> open(cmp);
    const double root_value = evaluator_.evaluate(root, {}, ctx);
    open.push({root, {}, root_value, root_value});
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
            Node child{std::move(c.result), node.path, 0.0, 0.0};
            // The one-kick limits are the root's ball position's.
            child.state.one_kick = false;
            child.state.kick_speed_known = false;
            child.path.push_back(c.action);
            child.value = evaluator_.evaluate(child.state, child.path, ctx);
            child.priority = expansionPriority(child);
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
