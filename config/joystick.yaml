# sensor_msgs/Joy on <namespace>/cockpit/joy -> the 12 pilot signals of Table 8.1
# (PilotInputs, normalised). value = offset + scale * axis (negated first when invert).
axes:
  column: {axis: 1, scale: 1.0, invert: true}      # stick back = column aft
  wheel: {axis: 0, scale: 1.0}
  pedal: {axis: 3, scale: 1.0}
  throttle: {axis: 2, scale: 0.5, offset: 0.5, invert: true}
buttons:
  brake_left: 4
  brake_right: 5
