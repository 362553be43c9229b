// Umbrella header of the skills layer.
#pragma once

#include "action/action_context.h"
#include "action/action_effector.h"
#include "action/body_move.h"
#include "action/dribble.h"
#include "action/intercept.h"
#include "action/kick_skills.h"
#include "action/kick_table.h"
#include "action/neck_view.h"
#include "action/tackle_goalie.h"
