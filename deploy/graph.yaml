# The dataflow of the fetch mesh: every node, the streams it reads and writes (with their
# message types, shared/schema.py), and how to start it. One file for everything:
#   - `make up` and the experiment runner start the `command` of every node with `launch: true`;
#   - the runtime (shared/runtime.py) subscribes a node to its `inputs` only, and refuses to
#     publish a stream that is not among its `outputs` (every node may also publish its error
#     events, `error/<node id>`);
#   - the in-memory bus (shared/memory_bus.py) wires the same node objects from this file;
#   - the README's key table and docs/protocol.md are generated from it
#     (`python -m shared.graph docs`; a test fails when they differ).
# Streams are the part of the key after `fetch/<robot>/`. `"**"` means every sample of every
# robot, undecoded (the recorder). Placeholders in `args`: {router} the router endpoint,
# {world} the default home's world file, {homes} a folder of further world files,
# {scenario} the default scenario, {recordings} the recording folder, {robots} the robots the
# mesh serves ("robot1,robot2", "4" for robot1..robot4, "" for any robot).
# `lockstep: true` marks the nodes of the lock-step loop of a robot's ticks: while one robot
# runs, the mesh's supervisor puts them and the router on one core (services/mesh/placement.py).
format: fetch-graph/1

router:
  module: services.router
  args: ["--listen", "{router}"]

nodes:
  - id: parser
    about: chunks a description and announces the trial
    module: services.parser
    node: services.parser.node:ParserNode
    launch: true
    args: ["--router", "{router}", "--world", "{world}", "--homes", "{homes}", "--scenario", "{scenario}", "--robots", "{robots}"]
    inputs:
      instruction: Instruction  # or plain UTF-8 text (the zenoh CLI)
      trial/end: TrialEnd  # the robot is free again
    outputs:
      trial/start: TrialStart
      chunks: ChunkTree

  - id: reasoner
    about: translates chunks into an RDT chain; ranks candidate furniture on request
    module: services.reasoner
    node: services.reasoner.node:ReasonerNode
    launch: true
    args: ["--router", "{router}", "--world", "{world}", "--homes", "{homes}", "--robots", "{robots}"]
    inputs:
      chunks: ChunkTree
    outputs:
      rdt: RdtChain
    queryables:
      ground: [GroundingQuery, GroundingReply]

  - id: planner
    about: the two-tier behaviour model; one velocity command per percept tick
    module: services.planner
    node: services.planner.node:PlannerNode
    launch: true
    lockstep: true  # on the lock-step loop of a robot's ticks
    args: ["--router", "{router}", "--world", "{world}", "--homes", "{homes}", "--robots", "{robots}"]
    inputs:
      trial/start: TrialStart
      rdt: RdtChain
      percepts: Percepts
      trial/end: TrialEnd  # ended elsewhere (timeout, runner, supervisor)
    outputs:
      cmd_vel: VelocityCommand
      behaviour: BehaviourState
      trial/end: TrialEnd
    queries:
      ground: [GroundingQuery, GroundingReply]

  - id: simulator
    about: differential-drive physics (pymunk), lock-step or real time
    module: services.simulator
    node: services.simulator.node:SimulatorNode
    launch: true
    lockstep: true  # on the lock-step loop of a robot's ticks
    args: ["--router", "{router}", "--world", "{world}", "--homes", "{homes}", "--robots", "{robots}"]
    inputs:
      trial/start: TrialStart
      cmd_vel: VelocityCommand
      trial/end: TrialEnd
    outputs:
      odom: Odometry
      trial/end: TrialEnd  # on timeout

  - id: perception
    about: the perception oracle (Kinect viewing cone); judges the final snapshot
    module: services.perception
    node: services.perception.node:PerceptionNode
    launch: true
    lockstep: true  # on the lock-step loop of a robot's ticks
    args: ["--router", "{router}", "--world", "{world}", "--homes", "{homes}", "--robots", "{robots}"]
    inputs:
      trial/start: TrialStart
      odom: Odometry
      trial/end: TrialEnd
    outputs:
      percepts: Percepts
      trial/snapshot: SensorSnapshot

  - id: recorder
    about: writes every sample of a trial to one Rerun .rrd file
    module: services.recorder
    node: services.recorder.node:RecorderNode
    launch: true
    args: ["--router", "{router}", "--world", "{world}", "--homes", "{homes}", "--out-dir", "{recordings}", "--robots", "{robots}"]
    inputs:
      "**": raw
    outputs:
      recording: RecordingSaved

  - id: ros2
    about: "the ROS 2 bridge: Twist on cmd_vel drives the robot, its odom goes out as Odometry (CDR)"
    module: services.ros2
    node: services.ros2.node:Ros2BridgeNode
    launch: false  # optional: make up ROS2=1, or make ros2 beside a running mesh (docs/ros2.md)
    args: ["--router", "{router}"]
    inputs:
      trial/start: TrialStart
      odom: Odometry
      trial/end: TrialEnd
    outputs:
      cmd_vel: VelocityCommand
    # ROS 2 topics: keys outside fetch/ in zenoh-bridge-ros2dds's form (the topic name,
    # `cmd_vel`, under the bridge's namespace if any) or rmw_zenoh's
    # (`<domain>/cmd_vel/geometry_msgs::msg::dds_::Twist_/RIHS01_<hash>`), CDR payloads
    ros2:
      inputs:
        cmd_vel: geometry_msgs/msg/Twist
      outputs:
        odom: nav_msgs/msg/Odometry
        instruction: std_msgs/msg/String

  - id: ros2_robot
    about: "a ROS 2 robot in the simulator's place: cmd_vel goes out as Twist, its Odometry comes in as odom"
    module: services.ros2
    node: services.ros2.robot:Ros2RobotNode
    launch: false  # optional, instead of the simulator: make up ROS2=robot (docs/ros2.md)
    args: ["--router", "{router}", "--role", "robot"]
    inputs:
      trial/start: TrialStart
      cmd_vel: VelocityCommand
      trial/end: TrialEnd
    outputs:
      odom: Odometry
    ros2:
      inputs:
        odom: nav_msgs/msg/Odometry
      outputs:
        cmd_vel: geometry_msgs/msg/Twist

  - id: runner
    about: the experiment runner and `fetch-robot fetch` (a client, not launched by the mesh)
    module: services.experiment
    launch: false
    inputs:
      odom: Odometry
      trial/end: TrialEnd
      trial/snapshot: SensorSnapshot
      recording: RecordingSaved
      error/parser: ErrorEvent  # a refused instruction (the robot busy, ...) ends the wait
    outputs:
      instruction: Instruction
      trial/record: TrialRecord
      trial/end: TrialEnd  # ends a stalled trial (aborted)

  - id: supervisor
    about: "the mesh's supervisor (`make up`, the runner): restarts a service that dies, ends its trials aborted"
    module: services.mesh
    node: services.mesh.supervisor_node:SupervisorNode
    launch: false
    inputs:
      instruction: Instruction
      trial/start: TrialStart
      trial/end: TrialEnd
    outputs:
      trial/end: TrialEnd  # aborted, naming the service that died

  - id: cli
    about: "a person with the `zenoh` command-line tool (`make put`), plain text or msgpack"
    module: zenoh
    launch: false
    outputs:
      instruction: Instruction
