#pragma once
// The coupling interface, everything a plugin must include: #include <sloshwing/sloshwing.hpp>.
// Helpers a plugin may use besides (Newmark integration, tanks, section parameters, the NACA 64A010)
// are in sloshwing/toolkit/ and are included one by one.
#include <sloshwing/context.hpp>
#include <sloshwing/errors.hpp>
#include <sloshwing/export.hpp>
#include <sloshwing/keys.hpp>
#include <sloshwing/linear_section.hpp>
#include <sloshwing/mass.hpp>
#include <sloshwing/motion.hpp>
#include <sloshwing/output.hpp>
#include <sloshwing/params.hpp>
#include <sloshwing/plugin.hpp>
#include <sloshwing/state.hpp>
#include <sloshwing/version.hpp>
