// A backend owns the robot's devices (simulated, recorded or real) and its
// time. The composition root (tools/) builds one, hands its interfaces() to
// the robot program, and calls advance() then the program's tick() in a loop:
// time moves only in advance(), never inside the robot program.
#pragma once

#include "aimbot/hal/robot_interfaces.hpp"

namespace aimbot::hal {

class Backend {
 public:
  virtual ~Backend() = default;
  // The role interfaces; they live as long as the backend.
  virtual RobotInterfaces interfaces() = 0;
  // Moves time to the backend's next moment: one physics step (sim), the next
  // recorded reading (replay), the next control period (real). Returns false
  // when there is nothing more (a log's end); time then stays where it is.
  virtual bool advance() = 0;
};

}  // namespace aimbot::hal
