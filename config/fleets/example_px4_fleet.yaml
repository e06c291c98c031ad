# A fleet file for launch/field.launch (docs/field.md "Fleet file"): one entry per vehicle, in robot order
# (entry i flies robot i). Keys: url (udpin:HOST:PORT, udpout:HOST:PORT, udp:HOST:PORT or a serial device
# /dev/...), sysid (1..254, unique), autopilot (px4 | ardupilot), and optionally origin ([x, y, z] [m]: the map-frame
# ENU position of the vehicle's EKF origin, or "start": the centre of its start cell, the default) or home
# ([lat, lon, alt]: where its EKF origin is, with geodetic_origin below), flight_height [m] (default z + i z_step of
# the launch), failsafe (land | rtl | hold: what the bridge commands when a lost link comes back; default land) and
# end_action (land | rtl, at the end of the run; default land), baud (serial only, default 57600).
# geodetic_origin: [lat, lon, alt] of the map frame's origin (the map's lower-left corner), needed by `home`.
geodetic_origin: [44.40560, 8.94630, 12.0]
vehicles:
  - url: "udpin:0.0.0.0:14541"   # PX4 on the companion radio link, sending to port 14541
    sysid: 1
    autopilot: px4
    origin: start
    failsafe: land
  - url: "udpin:0.0.0.0:14542"
    sysid: 2
    autopilot: px4
    home: [44.40563, 8.94641, 12.0]  # its EKF origin, 8.76 m east and 3.33 m north of the map origin (pymap3d)
    failsafe: rtl
    end_action: rtl
  - url: "/dev/ttyUSB0"              # an ArduPilot Copter on a telemetry radio (serial)
    sysid: 3
    autopilot: ardupilot
    baud: 57600
    origin: [10.0, 2.5, 0.0]
