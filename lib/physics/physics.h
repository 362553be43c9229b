// Umbrella header of the physics layer: the one model of rcssserver 19's physics
// used by prediction, skills, the intercept table, chain action and tests.
#pragma once

#include "physics/ball_model.h"
#include "physics/catch_model.h"
#include "physics/collision.h"
#include "physics/kick_model.h"
#include "physics/physics_types.h"
#include "physics/player_model.h"
#include "physics/stamina_model.h"
#include "physics/tackle_model.h"
