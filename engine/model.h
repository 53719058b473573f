// The fixed description of a robot: what a model file says, with units.
// Nothing here changes while a simulation runs (see state.h for what does).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/sensors.h"

namespace scout {

// Engine frame: x forward, y up (gravity along -y), z lateral (right-handed).
// Pitch is the rotation about +z (nose up positive); a leg angle is measured from
// the downward vertical, positive when the toe is ahead of the hip.

struct BodyModel {
  double mass_kg = 0;  // kg
  // kg m^2, principal moments about x (roll), y (yaw), z (pitch)
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  // m, box: length (x), height (y), width (z)
};

struct SegmentModel {
  double mass_kg = 0;         // kg
  double inertia_kgm2 = 0;    // kg m^2, about its own centre of mass, same for every axis
  double com_from_hip_m = 0;  // m, along the leg, measured at full extension
};

struct SpringModel {
  double stiffness_npm = 0;         // N/m
  double damping_nspm = 0;          // N s/m
  double pretension_n = 0;          // N, spring force when the leg rests on its stop
  double rest_length_m = 0;         // m, hip to the toe's far end at full extension (the stop)
  double travel_m = 0;              // m, compression allowed before the lower stop
  double stop_bounce = 0;           // 0..1, restitution of the mechanical stops
  double stop_stiffness_npm = 1e5;  // N/m, stiffness of the stops' contact
  double friction_n = 0;            // N, Coulomb friction in the prismatic joint (§2.5.1)
};

struct ToeModel {
  double radius_m = 0;    // m
  double friction = 0;    // Coulomb coefficient (dimensionless)
  double elasticity = 0;  // coefficient of restitution 0..1
};

// A hip actuator: DC motor, gearhead and belt. The operating region follows from
// these constants (see motor.h); `count` motors act together in a lumped leg.
struct MotorModel {
  double supply_v = 0;                 // V
  double torque_constant_nmpa = 0;     // N m / A, at the motor shaft
  double terminal_resistance_ohm = 0;  // ohm
  double gear_ratio = 0;               // gearhead reduction
  double belt_ratio = 0;               // sprocket reduction
  double gear_efficiency = 0;          // 0..1
  double belt_efficiency = 0;          // 0..1
  double current_limit_a = 0;          // A, amplifier limit
  int count = 1;                       // motors driving this leg (2 for a lumped pair)
};

struct LegSensorModel {
  double stance_on_m = 0;         // m, compression that declares stance
  double stance_off_m = 0;        // m, compression below which stance ends (hysteresis)
  double unloading_rate_mps = 0;  // m/s, extension rate that starts unloading
};

struct LegModel {
  std::string name;
  Eigen::Vector3d hip_m = Eigen::Vector3d::Zero();  // m, hip position in the body frame
  SegmentModel upper;                               // rotates with the hip
  SegmentModel lower;                               // slides in the upper leg, carries the toe
  SpringModel spring;
  ToeModel toe;
  MotorModel motor;
  LegSensorModel sensor;
  double hip_limit_rad = 0;  // rad, |hip angle| allowed by the mechanism (0 = none)
};

struct ContactModel {
  double stiffness_npm = 0;    // N/m, ground contact stiffness
  double body_friction = 0.6;  // friction of the body on the ground
};

// Two legs that a controller may read and command as one, like the planar model's
// lumped leg (a model file's `pairs`; docs/controllers.md).
struct LegPair {
  std::string name;
  int legs[2] = {-1, -1};  // indices into Model::legs, in the order the file gives
};

struct Model {
  std::string name;
  std::string source;          // file it was read from, for messages
  bool planar = false;         // held in the sagittal (x-y) plane
  double gravity_mps2 = 9.81;  // m/s^2
  BodyModel body;
  std::vector<LegModel> legs;
  ContactModel contact;
  SensorModel sensors;         // what the sensor model reads with (optional in the file)
  std::vector<LegPair> pairs;  // ordered by their first leg; empty: no pair views

  int leg_index(const std::string& leg_name) const;  // -1 when absent
  double total_mass_kg() const;
};

// Checks every value against its physical range; throws ModelError naming the field.
void validate(const Model& model);

}  // namespace scout
