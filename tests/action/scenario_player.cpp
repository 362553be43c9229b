// A player for the real-server scenarios (tests/action/scenario.py), on the skills:
//   --scenario dribble    intercept the ball, dribble to the penalty area, shoot
//   --scenario intercept  intercept the moving ball, then hold it
//   --scenario passive    stand still (only the neck follows the ball)
// Every other option goes to the normal player options. Prints "plan CYCLE at TIME" whenever
// it plans an intercept in play_on, and "kick TIME" for every kick it sends.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "action/action.h"
#include "agent/options.h"
#include "agent/player_agent.h"
#include "protocol/command.h"

namespace ss2d {
namespace {

class ScenarioPlayer final : public PlayerAgent {
  public:
    ScenarioPlayer(PlayerConfig config, std::string scenario)
        : PlayerAgent(std::move(config)), scenario_(std::move(scenario)) {}

  protected:
    void decide(CommandBuffer& commands) override {
        const WorldModel& wm = world();
        if (game().mode != PlayMode::PlayOn || scenario_ == "passive") {
            if (wm.ball().known()) NeckToBall().execute(wm, commands);
            return;
        }
        const PlayerType& type = selfPlayerType(wm);
        if (!table_ || table_->typeId() != type.id) {
            table_ = std::make_unique<KickTable>(game().server_param, type);
        }
        if (!wm.ball().known() || wm.ball().pos_count > 3) {
            NeckScan().execute(wm, commands);
            commands.setBody(command::turn(60.0));
            return;
        }
        const ActionContext ctx(wm);
        if (!ctx.kickable()) {
            const InterceptPlan p = Intercept().plan(wm);
            std::printf("plan %d at %d\n", p.cycle, game().time.cycle);
            std::fflush(stdout);
            if (!Intercept().execute(wm, commands)) StopBall().execute(wm, commands);
        } else if (scenario_ == "intercept") {
            HoldBall hold;
            hold.table = table_.get();
            hold.execute(wm, commands);
        } else {
            const Vector2D ball = wm.ball().pos;
            const bool in_area = ball.x > ServerParam::PENALTY_AREA_X + 2.0 &&
                                 std::fabs(ball.y) < ServerParam::PENALTY_AREA_HALF_WIDTH - 4.0;
            bool done = false;
            if (in_area) {
                SmartKick shoot;
                shoot.table = table_.get();
                shoot.target = Vector2D(ServerParam::PITCH_HALF_LENGTH, ball.y > 0 ? 4.0 : -4.0);
                shoot.speed = 3.0;
                shoot.min_speed = 2.2;
                done = shoot.execute(wm, commands);
            }
            if (!done) {
                Dribble d;
                d.table = table_.get();
                d.target = Vector2D(45.0, 0.0);
                d.execute(wm, commands);
            }
        }
        if (commands.body().rfind("(kick", 0) == 0) {
            std::printf("kick %d\n", game().time.cycle);
            std::fflush(stdout);
        }
        ChangeView().execute(wm, commands);
        NeckBallAndPlayers().execute(wm, commands);
    }

  private:
    std::string scenario_;
    std::unique_ptr<KickTable> table_;
};

}  // namespace
}  // namespace ss2d

int main(int argc, char** argv) {
    std::string scenario = "dribble";
    std::vector<const char*> rest;
    for (int i = 0; i < argc; ++i) {
        if (std::strcmp(argv[i], "--scenario") == 0 && i + 1 < argc) {
            scenario = argv[++i];
            continue;
        }
        rest.push_back(argv[i]);
    }
    auto parsed =
        ss2d::parsePlayerOptions(static_cast<int>(rest.size()), rest.data(), std::cout, std::cerr);
    if (!parsed.config) return parsed.exit_code;
    ss2d::ScenarioPlayer player(*parsed.config, scenario);
    return player.run();
}
