# valley: a paper-scale local scenario (Maddula, Minai & Polycarpou, section 2):
# a 40 km x 40 km area, 40 threats (14 with hard keep-out radii of 500-1500 m,
# weights 0.5-2.0 scaling their eq. (2) risk), 8 ArduPilot copters, 24 targets.
# Positions are metres east (x) and north (y) of the origin, the south-west corner.
# Generated once with a seeded numpy Generator (seed 20240607), rounded to 10 m;
# every UAV start is >= 2 km and every target >= 1.5 km from every threat centre,
# and >= 500 m outside every keep-out circle.
version: 1
name: valley
frame: local
origin: {lat: 47.3977, lon: 8.5456, alt: 488}   # ground height AMSL at the origin (m)
area: {min: [0, 0], max: [40000, 40000]}
vehicle: {firmware: ardupilot, type: copter, altitude: 80, speed: 15, acceptance_radius: 5}

uavs:                # altitude: m above home; speed: m/s; sysid: MAVLink system id
  - {id: alpha, start: [32750, 2390], altitude: 100, speed: 18, sysid: 1}
  - {id: bravo, start: [12900, 17350], altitude: 100, speed: 13, sysid: 2}
  - {id: charlie, start: [20390, 20260], altitude: 70, speed: 15, sysid: 3}
  - {id: delta, start: [2900, 6920], altitude: 80, speed: 12, sysid: 4}
  - {id: echo, start: [20610, 31290], altitude: 80, speed: 18, sysid: 5}
  - {id: foxtrot, start: [9570, 32070], altitude: 70, speed: 12, sysid: 6}
  - {id: golf, start: [24110, 33110], altitude: 60, speed: 13, sysid: 7}
  - {id: hotel, start: [27660, 1630], altitude: 120, speed: 17, sysid: 8}

targets:             # loiter: seconds on station (the paper's task performance time)
  - {id: t1, position: [21440, 28080]}
  - {id: t2, position: [4940, 20800]}
  - {id: t3, position: [16270, 29380]}
  - {id: t4, position: [15230, 12800]}
  - {id: t5, position: [15030, 31320]}
  - {id: t6, position: [34940, 4050]}
  - {id: t7, position: [1250, 6610]}
  - {id: t8, position: [35710, 30020]}
  - {id: t9, position: [8220, 2340]}
  - {id: t10, position: [11630, 31630], loiter: 20}
  - {id: t11, position: [34660, 31950], loiter: 10}
  - {id: t12, position: [5290, 12690], loiter: 20}
  - {id: t13, position: [22510, 3830]}
  - {id: t14, position: [22050, 7040]}
  - {id: t15, position: [20820, 1670]}
  - {id: t16, position: [33860, 7640], loiter: 10}
  - {id: t17, position: [22450, 35140], loiter: 20}
  - {id: t18, position: [13750, 23740], loiter: 20}
  - {id: t19, position: [9580, 26590], loiter: 10}
  - {id: t20, position: [36610, 3580], loiter: 20}
  - {id: t21, position: [18770, 4570], loiter: 10}
  - {id: t22, position: [1610, 19670]}
  - {id: t23, position: [26120, 14700]}
  - {id: t24, position: [26970, 33730], loiter: 20}

threats:             # radius: hard keep-out (m); weight: scales the threat's risk term
  - {id: d1, position: [6450, 16640], weight: 1.9, radius: 1050}
  - {id: d2, position: [19230, 33090], weight: 1.6, radius: 850}
  - {id: d3, position: [25320, 5630], weight: 1.1}
  - {id: d4, position: [21000, 12620], weight: 1.5, radius: 500}
  - {id: d5, position: [18000, 19900], weight: 1.2}
  - {id: d6, position: [30070, 3910], weight: 1.4}
  - {id: d7, position: [28040, 8730], weight: 1.9}
  - {id: d8, position: [17070, 21830], weight: 1.1, radius: 1300}
  - {id: d9, position: [18240, 36430], weight: 1.6}
  - {id: d10, position: [5880, 35290], weight: 1.4, radius: 550}
  - {id: d11, position: [6220, 27110], weight: 1.6}
  - {id: d12, position: [33520, 30540], weight: 1.2, radius: 650}
  - {id: d13, position: [35600, 21510], weight: 1.9, radius: 1050}
  - {id: d14, position: [27960, 26040], weight: 0.8}
  - {id: d15, position: [22820, 2300], weight: 1.6}
  - {id: d16, position: [18940, 27590], weight: 1.4, radius: 750}
  - {id: d17, position: [17380, 14290], weight: 1.3}
  - {id: d18, position: [10640, 34250], weight: 0.8, radius: 750}
  - {id: d19, position: [24900, 23560], weight: 1.5, radius: 950}
  - {id: d20, position: [17060, 8620], weight: 0.9, radius: 1350}
  - {id: d21, position: [33900, 28130], weight: 0.8}
  - {id: d22, position: [7180, 34870], weight: 1.5}
  - {id: d23, position: [26240, 19270], weight: 1.8}
  - {id: d24, position: [14400, 11000], weight: 0.9, radius: 1450}
  - {id: d25, position: [21620, 17810], weight: 1.5}
  - {id: d26, position: [28240, 11140], weight: 0.7}
  - {id: d27, position: [37720, 13780], weight: 0.8}
  - {id: d28, position: [37970, 2280], weight: 1.8}
  - {id: d29, position: [25930, 19660], weight: 1.9, radius: 850}
  - {id: d30, position: [23720, 27730], weight: 1.6}
  - {id: d31, position: [35320, 11340], weight: 0.9, radius: 1450}
  - {id: d32, position: [3190, 35200], weight: 1.8}
  - {id: d33, position: [32490, 31660], weight: 1.1}
  - {id: d34, position: [8470, 9310], weight: 2.0}
  - {id: d35, position: [25660, 20330], weight: 0.6}
  - {id: d36, position: [27320, 5590], weight: 1.6}
  - {id: d37, position: [32550, 35770], weight: 0.8}
  - {id: d38, position: [5670, 16910], weight: 1.3}
  - {id: d39, position: [15750, 8320], weight: 0.7}
  - {id: d40, position: [29050, 31490], weight: 1.4}

planner: {method: two-stage, refine: true, seed: 0, return_home: false}
mission: {end: loiter}
