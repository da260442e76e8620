// qorient: every public header. Each also compiles on its own.
#ifndef QORIENT_QORIENT_HPP
#define QORIENT_QORIENT_HPP

#include <qorient/fixed.hpp>
#include <qorient/mat.hpp>
#include <qorient/math.hpp>
#include <qorient/quat.hpp>
#include <qorient/scalar.hpp>
#include <qorient/status.hpp>
#include <qorient/vec.hpp>

#endif
