# The `motive` command line: exit codes, --help, errors on stderr.
#   cmake -DMOTIVE=... -DDUPLICATE_DIR=... -DCORPUS=... -P cli_test.cmake
# Chrono's vehicle data: MOTIVE_CHRONO_DATA at test time overrides the default
if(DEFINED ENV{MOTIVE_CHRONO_DATA} AND NOT "$ENV{MOTIVE_CHRONO_DATA}" STREQUAL "")
  set(CORPUS $ENV{MOTIVE_CHRONO_DATA})
endif()
string(RANDOM LENGTH 8 _id)
set(tmp /tmp/motive-cli-test-${_id})
file(REMOVE_RECURSE ${tmp})
file(MAKE_DIRECTORY ${tmp})

# check(<expected rc> <stdout|stderr> <text or ""> <args>...)
function(check rc where text)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE got OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(where STREQUAL "stdout")
    set(stream "${out}")
  else()
    set(stream "${err}")
  endif()
  string(FIND "${stream}" "${text}" at)
  if(NOT got STREQUAL "${rc}" OR at LESS 0)
    file(REMOVE_RECURSE ${tmp})
    message(FATAL_ERROR "`${ARGN}`: expected exit ${rc} and \"${text}\" on ${where}; got exit ${got}\n"
                        "stdout:\n${out}\nstderr:\n${err}")
  endif()
endfunction()

set(M ${MOTIVE})
check(0 stdout "usage: motive <command>" ${M} --help)
check(2 stderr "usage: motive <command>" ${M})
check(2 stderr "motive: unknown command 'bogus'" ${M} bogus)
foreach(c plugins describe validate new-plugin)
  check(0 stdout "usage: motive ${c}" ${M} ${c} --help)
endforeach()
check(2 stderr "motive validate: expected one FILE" ${M} validate)
check(2 stderr "motive validate: unknown option --bogus" ${M} validate x.json --bogus)
check(2 stderr "--data-root needs a value" ${M} validate x.json --data-root)
check(2 stderr "--threads needs a whole number from 1 to 256, got '0'" ${M} run x.yaml --threads 0)
check(2 stderr "--threads needs a whole number from 1 to 256, got '2x'" ${M} run x.yaml --threads 2x)
check(2 stderr "--threads needs a value" ${M} run x.yaml --threads)

check(0 stdout "Chassis RigidChassis" ${M} plugins)
check(0 stdout "\"Moments of Inertia\"  vector3 [kg m^2], required" ${M} describe RigidChassis)
check(0 stdout "Chassis RigidChassis:" ${M} describe Chassis RigidChassis)
check(1 stderr "no plugin provides a template named RigidChasis; closest: RigidChassis" ${M} describe RigidChasis)

# BrakeShafts: every key with its unit; a bad value refused before any build
check(0 stdout "\"Maximum Torque\"  number [N m], required" ${M} describe BrakeShafts)
check(0 stdout "\"Shaft Inertia\"  number [kg m^2], required" ${M} describe BrakeShafts)
check(0 stdout "\"Maximum Pitch\"  number [rad], required" ${M} describe Balancer)
check(0 stdout "\"Pin Location\"  vector3 [m], required" ${M} describe Subchassis Balancer)
check(0 stdout "\"Subchassis Location\"  vector3 [m], required" ${M} describe WheeledVehicle)
file(WRITE ${tmp}/brake.json [=[{ "Name": "b", "Type": "Brake", "Template": "BrakeShafts",
  "Maximum Torque": -5, "Shaft Inertia": 0.4 }]=])
check(1 stderr "${tmp}/brake.json:2:21 /Maximum Torque: expected a number > 0 N m, got -5 [Brake BrakeShafts]"
      ${M} validate ${tmp}/brake.json)

# validate: a good file, JSON and YAML
file(WRITE ${tmp}/chassis.json [=[{
  "Name": "box", "Type": "Chassis", "Template": "RigidChassis",
  "Components": [ {"Centroidal Frame": {"Location": [0, 0, 0.5]}, "Mass": 1000,
                   "Moments of Inertia": [500, 1500, 1800]} ],
  "Driver Position": {"Location": [0.5, 0.4, 1]},
  "Colour": "red"
}]=])
check(0 stdout "Chassis RigidChassis 'box' (${tmp}/chassis.json): 1 body, 0 shafts, 0 joints, 0 force elements"
      ${M} validate ${tmp}/chassis.json)
check(0 stderr "warning: ${tmp}/chassis.json:6:13 /Colour: unknown key \"Colour\"" ${M} validate ${tmp}/chassis.json)
check(1 stderr "${tmp}/chassis.json:6:13 /Colour: unknown key \"Colour\" [Chassis RigidChassis]"
      ${M} validate ${tmp}/chassis.json --strict)
file(WRITE ${tmp}/chassis.yaml [=[Name: box
Type: Chassis
Template: RigidChassis
Components:
  - Centroidal Frame: {Location: [0, 0, 0.5]}
    Mass: 1000
    Moments of Inertia: [500, 1500, 1800]
Driver Position:
  Location: [0.5, 0.4, 1]
]=])
check(0 stdout "valid (0 warning(s))" ${M} validate ${tmp}/chassis.yaml)

# issue 17: a file that names no template is an error, not "valid"; nested
# YAML aliases stop at the reader's budget, naming the file
file(WRITE ${tmp}/nothing.json "{\"Name\": \"no template\", \"Mass\": 3}\n")
check(1 stderr "${tmp}/nothing.json: no node names a \"Type\" and a \"Template\"; nothing to build"
      ${M} validate ${tmp}/nothing.json)
check(1 stderr "${tmp}/nothing.json: no node names a \"Type\" and a \"Template\"; nothing to build"
      ${M} run ${tmp}/nothing.json)
file(WRITE ${tmp}/laughs.yaml [=[a: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]
b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a]
c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b]
d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c]
e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d]
f: &f [*e, *e, *e, *e, *e, *e, *e, *e, *e]
g: &g [*f, *f, *f, *f, *f, *f, *f, *f, *f]
h: &h [*g, *g, *g, *g, *g, *g, *g, *g, *g]
i: &i [*h, *h, *h, *h, *h, *h, *h, *h, *h]
]=])
check(1 stderr "${tmp}/laughs.yaml:1:8 /g/0/4/8/3/1/7/0: the YAML expands to more than 1000000 values, each use of an alias counted (the reader's limit)"
      ${M} validate ${tmp}/laughs.yaml)

# validate: malformed, missing, relative to --data-root and MOTIVE_DATA_PATH
file(WRITE ${tmp}/bad.json "{\n  \"Type\": \"Chassis\"\n  \"Template\": \"RigidChassis\"\n}\n")
check(1 stderr "${tmp}/bad.json:3:3: JSON syntax error: expected ',' or '}'" ${M} validate ${tmp}/bad.json)
check(1 stderr "nowhere.json: cannot find the file (searched " ${M} validate nowhere.json)
file(MAKE_DIRECTORY ${tmp}/root/vehicle)
file(WRITE ${tmp}/root/vehicle/v.json [=[{"Name": "v", "Type": "Chassis", "Template": "RigidChassis",
  "Rear": {"Input File": "vehicle/missing.json"},
  "Components": [ {"Centroidal Frame": {"Location": [0, 0, 0]}, "Mass": 1, "Moments of Inertia": [1, 1, 1]} ],
  "Driver Position": {"Location": [0, 0, 0]}}]=])
check(1 stderr "vehicle/v.json:2:26 /Rear/Input File: cannot find \"vehicle/missing.json\""
      ${M} validate vehicle/v.json --data-root ${tmp}/root)
check(1 stderr "referred to by vehicle/v.json"
      ${CMAKE_COMMAND} -E env MOTIVE_DATA_PATH=${tmp}/root ${M} validate vehicle/v.json)

# a scenario's own plugin folders
# (only from trusted folders, or when the user says so: a scenario from
# elsewhere must not run a library of its choice)
file(WRITE ${tmp}/scenario.json "{\"Type\": \"Brake\", \"Template\": \"ThrowingBrake\", \"Plugin Folders\": [\"${DUPLICATE_DIR}\"]}")
check(1 stderr "scenario.json:1:67 /Plugin Folders/0: plugin folder \"${DUPLICATE_DIR}\" is not under a trusted plugin folder (the install's, MOTIVE_PLUGIN_PATH, --plugin-dir): a config cannot load code from elsewhere unless run with --trust-config-plugins"
      ${M} validate ${tmp}/scenario.json)
check(1 stderr "cannot create: ThrowingBrake always throws [Brake ThrowingBrake]" ${M} validate ${tmp}/scenario.json --trust-config-plugins)
get_filename_component(_dup_parent ${DUPLICATE_DIR} DIRECTORY)
check(1 stderr "cannot create: ThrowingBrake always throws [Brake ThrowingBrake]" ${M} validate ${tmp}/scenario.json --plugin-dir ${_dup_parent})
check(1 stderr "cannot create: ThrowingBrake always throws [Brake ThrowingBrake]"
      ${CMAKE_COMMAND} -E env MOTIVE_PLUGIN_PATH=${_dup_parent} ${M} validate ${tmp}/scenario.json)
# a way out of a trusted folder is not under it
file(WRITE ${tmp}/scenario_up.json "{\"Type\": \"Brake\", \"Template\": \"ThrowingBrake\", \"Plugin Folders\": [\"${tmp}/../elsewhere\"]}")
check(1 stderr "is not under a trusted plugin folder" ${M} validate ${tmp}/scenario_up.json --plugin-dir ${tmp})
# no config names a library
file(GLOB _dup_lib ${DUPLICATE_DIR}/*.so)
file(WRITE ${tmp}/scenario_lib.json "{\"Type\": \"Brake\", \"Template\": \"ThrowingBrake\", \"Plugin Folders\": [\"${_dup_lib}\"]}")
check(1 stderr "\"Plugin Folders\" lists folders, and no config can name a library" ${M} validate ${tmp}/scenario_lib.json --trust-config-plugins)

# --set: top-level keys of the scenario from the command line
check(2 stderr "motive run: --set needs KEY=VALUE, got 'Duration'" ${M} run ${tmp}/scenario.json --set Duration)
file(WRITE ${tmp}/set.yaml "Type: Brake\nTemplate: BrakeSimple\nDuration [s]: 1\n")
check(1 stderr "--set \"Duration [s]=abc\":1:1 /Duration [s]" ${M} run ${tmp}/set.yaml --set "Duration [s]=abc")

# the Chrono corpus, when present
if(EXISTS ${CORPUS}/hmmwv/chassis/HMMWV_Chassis.json)
  check(0 stdout "total: 1 of 1 subsystems built, 1 body"
        ${M} validate hmmwv/chassis/HMMWV_Chassis.json --data-root ${CORPUS})
  # the whole HMMWV from Chrono's files, assembled and checked by the kernel
  check(0 stdout "total: 13 of 13 subsystems built, 19 bodies"
        ${M} validate hmmwv/vehicle/HMMWV_Vehicle_4WD.json --data-root ${CORPUS})
  # Chrono's tracked M113 from its files
  check(0 stdout "valid ("
        ${M} validate M113/vehicle/M113_Vehicle_SinglePin.json --data-root ${CORPUS})
endif()
# a template no plugin provides names what is missing
file(WRITE ${tmp}/hover.json "{\"Type\": \"Vehicle\", \"Template\": \"HoverVehicle\"}")
check(1 stderr "no plugin provides Vehicle HoverVehicle" ${M} validate ${tmp}/hover.json)

# new-plugin
check(2 stderr "unknown category 'Brakes'; closest: Brake" ${M} new-plugin X --category Brakes --dir ${tmp}/x)
check(2 stderr "NAME must be a C++ identifier" ${M} new-plugin 9x --category Brake --dir ${tmp}/x)
check(0 stdout "wrote ${tmp}/x/CMakeLists.txt" ${M} new-plugin MyBrake --category Brake --dir ${tmp}/x)
check(4 stderr "exists and is not empty" ${M} new-plugin MyBrake --category Brake --dir ${tmp}/x)

file(REMOVE_RECURSE ${tmp})
message(STATUS "motive command line: ok")
