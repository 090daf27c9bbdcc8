# The original robot's devices for the real backend (issue 13):
#   aimbot run SCENARIO.yaml --backend real --devices robot/original_robot_devices.yaml --out DIR
# Keys and their ranges: hal/real/include/aimbot/hal/real/real_devices.hpp.
# Addresses are the devices' factory settings; change them to your wiring.
urdf: aimbot.urdf
control_period_s: 0.02
startup_timeout_s: 30
laser: {host: 192.168.0.1, port: 2111}          # SICK LMS100, CoLa-A
imu: {device: /dev/ttyUSB0, baud: 38400}        # Microstrain 3DM-GX1
drive: {device: /dev/ttyS0, baud: 9600, left_address: 1, right_address: 2, right_reversed: true}  # SmartMotors
pan_tilt:                                       # two hobby servos on PWM chip 0
  sysfs_root: /sys/class/pwm
  chip: 0
  pan: {channel: 0}
  tilt: {channel: 1}
camera: {uri: ""}                               # ASUS Xtion through OpenNI2: the first device found
estop: {value_file: /sys/class/gpio/gpio17/value, engaged_value: "1"}
