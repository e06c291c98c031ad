# Two emulated PX4 vehicles on loopback (scripts/field_emulator-style ports of field_emulated.launch), for trying
# launch/field.launch without hardware: start `field_emulator --url udpout:127.0.0.1:14650 --sysid 1` and
# `... :14651 --sysid 2` first (docs/field.md "Trying field.launch on loopback").
vehicles:
  - {url: "udpin:127.0.0.1:14650", sysid: 1, autopilot: px4, origin: start}
  - {url: "udpin:127.0.0.1:14651", sysid: 2, autopilot: px4, origin: start}
