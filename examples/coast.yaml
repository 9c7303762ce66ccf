# coast: a small geodetic scenario on the Monterey Bay shore (California), written by hand.
# Three PX4 vehicles (two copters and a VTOL), six targets along the coast and five
# threats, three of them with hard keep-out circles. Positions are WGS 84 latitude and
# longitude in degrees; missionplan plans in a local plane tangent at the origin
# (x metres east, y metres north) and converts back when it writes the missions.
version: 1
name: coast
frame: geodetic
origin: {lat: 36.6350, lon: -121.8500, alt: 2}   # tangent point; alt = ground AMSL there (m)
area:                                            # south-west and north-east corners
  min: {lat: 36.5800, lon: -121.9600}
  max: {lat: 36.7100, lon: -121.7500}
vehicle: {firmware: px4, type: copter, altitude: 50, speed: 10, acceptance_radius: 3}

uavs:                # altitude: m above home; speed: m/s; sysid defaults to the list position
  - {id: kilo, start: {lat: 36.6350, lon: -121.8500}}
  - {id: lima, start: {lat: 36.6000, lon: -121.8900}}
  - {id: mike, start: {lat: 36.6850, lon: -121.7850}, type: vtol, altitude: 90, speed: 18}

targets:             # loiter: seconds on station
  - {id: c1, position: {lat: 36.6950, lon: -121.9350}}
  - {id: c2, position: {lat: 36.6600, lon: -121.9150}, loiter: 15}
  - {id: c3, position: {lat: 36.6200, lon: -121.9450}}
  - {id: c4, position: {lat: 36.5900, lon: -121.8000}}
  - {id: c5, position: {lat: 36.6500, lon: -121.7650}}
  - {id: c6, position: {lat: 36.7000, lon: -121.8500}, loiter: 30}

threats:             # radius: hard keep-out (m); weight scales the threat's risk term
  - {id: s1, position: {lat: 36.6450, lon: -121.8850}, radius: 600, weight: 1.5}
  - {id: s2, position: {lat: 36.6100, lon: -121.8300}, radius: 400}
  - {id: s3, position: {lat: 36.6750, lon: -121.8700}, weight: 0.8}
  - {id: s4, position: {lat: 36.6050, lon: -121.9250}, radius: 300}
  - {id: s5, position: {lat: 36.6700, lon: -121.8100}, weight: 2.0}

planner: {method: two-stage, refine: true, seed: 0, return_home: true}
mission: {end: rtl}  # with return_home: true the way back is planned around the threats
