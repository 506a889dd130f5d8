#pragma once
/// \file
/// The multi-rover domain: everything a user of moshape::rover needs.

#include <moshape/problems/rover/geometry.hpp>
#include <moshape/problems/rover/policy.hpp>
#include <moshape/problems/rover/rover_problem.hpp>
#include <moshape/problems/rover/scenario.hpp>
#include <moshape/problems/rover/world.hpp>
