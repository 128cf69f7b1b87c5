# ROMIE's parameters: what the URDF cannot say. Geometry (wheel radius, track, lidar pose,
# auger stroke) and motor limits (wheel torque and speed) are read from the URDF itself.
urdf: romie.urdf
base_link: base_link

wheels:
  left: [wheel_front_left_joint, wheel_rear_left_joint]
  right: [wheel_front_right_joint, wheel_rear_right_joint]
  friction: 1.0          # tyre side of the contact; Bullet multiplies it by the ground's

drive:
  max_speed_mps: 1.2     # a loaded field robot on rough ground (Husky: 1.0, Warthog: 5)
  max_accel_mps2: 0.5
  max_yaw_rate_radps: 0.8
  max_yaw_accel_radps2: 1.5
  # Skid steering slips sideways when it turns; on soft ground the chassis yaws slower than the
  # wheel speed difference over the track says, i.e. the effective track is wider than the
  # geometric one (Mandow et al., 2007). With the sim's tyre friction (box-limited, along and
  # across each tyre) the measured turn rate is 0.87-0.97 of the command: see robot/README.md.
  track_scale: 1.0

lidar:
  link: lidar_link
  beams: 360             # per layer, over the field of view
  # 4 of the sensor's 16 rings: -15, -10, -5 and 0 degrees. The level ring alone, 0.75 m up,
  # misses every boulder lower than that (most of them: measured 25 collisions and 5 sites
  # given up in scenarios/boulder-field.yaml, against none with the tilted rings).
  layers: 4
  vertical_fov_deg: 15
  fov_deg: 360
  rate_hz: 10
  max_range_m: 12
  range_noise_m: 0.01    # one standard deviation

auger:
  joint: auger_joint     # prismatic; its limits give the stroke, its velocity limit the feed speed

# the ray-cast wheel model (physics.robot_model: raycast; robot/raycast_robot.h): what the URDF
# cannot say about a tyre on soil. 60 kN/m per wheel: 6 mm of static sag under 156 kg.
raycast_wheels:
  suspension_stiffness_npm: 60000
  suspension_damping_ratio: 1.0   # of each wheel's static load on its spring: critically damped
  contact_iterations: 20          # sequential-impulse passes over the 12 wheel-ground rows per step
