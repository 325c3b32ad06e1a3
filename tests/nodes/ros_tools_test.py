#!/usr/bin/python3
"""The ROS tools read every topic of a voyage over ROS 1, with nothing but <build>/ros/setup.bash.

A private roscore on a free port on 127.0.0.1 (stopped by its own PID, also on failure), the
predictor and the simulator nodes of the T1 voyage (/use_sim_time set with rosparam, as the
launch file does), and around them the tools a ROS user reaches for, in an environment made by
sourcing the build's setup file:
  * `rostopic echo -n 1` on every topic the voyage publishes, each started before the data
    flows (warnings are published on change and every 10 s, the second transducer only before
    its dropout): each prints one message whose fields say what the topic carries; the master
    lists no published topic that is not echoed;
  * `rostopic pub -1 /stability/ack` (a request to repeat the sensor-lost caution) reaches the
    predictor, whose /diagnostics then count it;
  * `rostopic hz /hull/imu` reports the scene's 100 Hz IMU rate (in simulated time: the tools
    follow /clock like the nodes);
  * `rosbag record` of the predictor's topics, then the rosbag Python API reads that bag and
    the committed bags/building_liquefaction.bag with the generated holdwatch_msgs classes
    (same MD5 as the bag's connections; values as bags/README.md states them).
Run by ctest with /usr/bin/python3 (the python3 on PATH may be one without ROS).

Usage: ros_tools_test.py <build dir> <source dir>
"""
import os
import signal
import socket
import subprocess
import sys
import tempfile
import time
import xmlrpc.client

import yaml

DURATION_S = 40  # simulated; the sensor-lost caution is raised at about 16 s
RATE = 2  # simulated seconds per wall second: a pace rostopic keeps up with on a loaded machine


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_for_port(port, timeout_s):
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        try:
            socket.create_connection(("127.0.0.1", port), 0.2).close()
            return True
        except OSError:
            time.sleep(0.1)
    return False


def wait_for_exit(pids, timeout_s):
    """True once every PID has exited (gone, or a zombie nobody reaped yet); those still
    running at the timeout are killed by their PID."""
    def running(pid):
        try:
            with open("/proc/%d/stat" % pid) as f:
                return f.read().rsplit(")", 1)[1].split()[0] != "Z"
        except OSError:
            return False
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if not any(running(p) for p in pids):
            return True
        time.sleep(0.1)
    for p in pids:
        if running(p):
            os.kill(p, signal.SIGKILL)
    return False


def sourced_env(setup, base):
    """The environment after `. <setup>` in bash, which is what a user's shell gets."""
    out = subprocess.run(["bash", "-c", '. "$1" && env -0', "bash", setup], env=base,
                         stdout=subprocess.PIPE, check=True).stdout.decode()
    return dict(kv.split("=", 1) for kv in out.split("\0") if "=" in kv)


class Process:
    """A child with its stdout and stderr in log files, stopped by its own PID (SIGINT, then
    SIGKILL)."""

    def __init__(self, argv, env, log):
        self.argv, self.log = argv, log
        with open(log, "wb") as out, open(log + ".err", "wb") as err:
            # SIGINT back to its default: a child of a background shell inherits it ignored,
            # and roscore's children would then outlive the SIGINT that stops it.
            self.p = subprocess.Popen(argv, env=env, stdout=out, stderr=err,
                                      preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))

    def wait(self, timeout_s):
        try:
            return self.p.wait(timeout_s)
        except subprocess.TimeoutExpired:
            return None

    def stop(self, grace_s=10):
        if self.p.poll() is None:
            self.p.send_signal(signal.SIGINT)
            if self.wait(grace_s) is None:
                self.p.kill()
                self.p.wait()
        return self.p.returncode

    def children(self):
        """PIDs of this process's children, read from /proc."""
        pids = []
        for task in os.listdir("/proc/%d/task" % self.p.pid):
            with open("/proc/%d/task/%s/children" % (self.p.pid, task)) as f:
                pids += [int(c) for c in f.read().split()]
        return pids

    def output(self, stream=""):
        with open(self.log + stream, errors="replace") as f:
            return f.read()


class Failure(Exception):
    pass


def check(condition, what, *logs):
    if not condition:
        raise Failure(what + "".join("\n--- %s:\n%s\n--- stderr:\n%s" % (p.log, p.output()[-2000:], p.output(".err")[-2000:])
                                     for p in logs))


def first_message(proc):
    """The one message `rostopic echo -n 1` printed, as YAML."""
    text = proc.output()
    check("---" in text, "no message from " + " ".join(proc.argv), proc)
    return yaml.safe_load(text.split("---")[0])


def system_state(master):
    code, _, state = xmlrpc.client.ServerProxy(master).getSystemState("/ros_tools_test")
    check(code == 1, "getSystemState failed")
    return state  # [publishers, subscribers, services], each [[topic, [nodes]], ...]


def run(build, source):
    tmp = tempfile.mkdtemp(prefix="hw-ros-tools-")
    port = free_port()
    master = "http://127.0.0.1:%d" % port
    base = dict(os.environ, ROS_MASTER_URI=master, ROS_IP="127.0.0.1", ROS_HOME=tmp,
                ROS_LOG_DIR=tmp + "/log")
    env = sourced_env(os.path.join(build, "ros", "setup.bash"), base)
    check(env["ROS_MASTER_URI"] == master, "setup.bash changed a ROS_MASTER_URI already set")
    nodes = os.path.join(build, "nodes")
    scene = os.path.join(source, "launch_configs", "scenes", "t1_small_voyage.yaml")
    procs = []

    def start(name, argv):
        p = Process(argv, env, os.path.join(tmp, name + ".log"))
        procs.append(p)
        return p

    core = start("roscore", ["roscore", "-p", str(port)])
    try:
        check(wait_for_port(port, 30), "roscore did not come up", core)
        rosparam = start("rosparam", ["rosparam", "set", "/use_sim_time", "true"])
        check(rosparam.wait(60) == 0, "rosparam set failed", rosparam)
        predictor = start("predictor", [os.path.join(nodes, "holdwatch_predictor_node"), "--transport", "ros",
                                        "--scene", scene, "--duration", str(DURATION_S)])

        sim_topics = ["/hull/imu", "/hold/1/pore_pressure/0", "/hold/1/pore_pressure/1", "/truth/state",
                      "/clock", "/diagnostics"]
        predictor_topics = ["/cargo/1/state", "/cargo/forecast", "/stability/warning"]
        echo = {t: start("echo" + t.replace("/", "_"), ["rostopic", "echo", "-n", "1", t])
                for t in sim_topics + predictor_topics}
        hz = start("hz", ["rostopic", "hz", "-w", "200", "/hull/imu"])
        bag = os.path.join(tmp, "predictor.bag")
        record = start("record", ["rosbag", "record", "-O", bag] + predictor_topics)

        # Every tool subscribed to the predictor's topics before any data flows; the simulator
        # waits for two subscribers (the predictor, the echo) on each sensor topic.
        end = time.monotonic() + 60
        while time.monotonic() < end:
            subs = dict((t, n) for t, n in system_state(master)[1])
            if all(len(subs.get(t, [])) >= 2 for t in predictor_topics):  # an echo and the recorder
                break
            time.sleep(0.2)
        else:
            check(False, "the tools did not subscribe to the predictor's topics: %s" % subs,
                  *(echo[t] for t in predictor_topics))
        simulator = start("simulator", [os.path.join(nodes, "holdwatch_simulator_node"), "--transport", "ros",
                                        "--scene", scene, "--duration", str(DURATION_S), "--rate", str(RATE),
                                        "--wait-for-subscribers", "2"])

        # The caution raised, acknowledged as a request to repeat from the command line.
        check(echo["/stability/warning"].wait(60) == 0, "no /stability/warning echoed", echo["/stability/warning"],
              predictor, simulator)
        warning = first_message(echo["/stability/warning"])
        check((warning["alert_id"], warning["instance"]) == (9201, 101) and "SENSOR LOST" in warning["text"],
              "unexpected first warning %s" % warning)
        acked = start("echo_acked", ["rostopic", "echo", "-n", "1", "/diagnostics", "--filter",
                                     "m.status[0].hardware_id == 'predictor' and "
                                     "any(v.key == 'acks' and v.value != '0' for v in m.status[0].values)"])
        ack = start("pub_ack", ["rostopic", "pub", "-1", "/stability/ack", "holdwatch_msgs/StabilityAck",
                                "{alert_id: 9201, instance: 101, command: 4}"])
        check(ack.wait(60) == 0, "rostopic pub /stability/ack failed", ack)
        check(acked.wait(60) == 0, "the predictor's /diagnostics never counted the acknowledgement", acked, predictor)

        check(simulator.wait(120) == 0, "the simulator did not finish the voyage", simulator)
        check(predictor.wait(60) == 0, "the predictor did not finish the voyage", predictor)
        published = {t for t, _ in system_state(master)[0]} - {"/rosout", "/rosout_agg"}

        for t, p in echo.items():
            check(p.wait(30) == 0, "rostopic echo -n 1 %s did not print a message" % t, p)
            check("Cannot load message class" not in p.output(".err"), "rostopic cannot decode " + t, p)
        check(published <= set(echo) | {"/stability/ack"}, "published but not echoed: %s" % (published - set(echo)))
        m = {t: first_message(p) for t, p in echo.items()}
        check(m["/hull/imu"]["header"]["frame_id"] == "imu_link", "/hull/imu: %s" % m["/hull/imu"])
        for j in (0, 1):
            check(m["/hold/1/pore_pressure/%d" % j]["fluid_pressure"] > 9e4, "pressure %d: absolute Pa" % j)
        check(m["/truth/state"]["holds"][0]["hold_index"] == 1, "/truth/state: %s" % m["/truth/state"])
        check("secs" in m["/clock"]["clock"], "/clock: %s" % m["/clock"])
        check(m["/diagnostics"]["status"][0]["hardware_id"] in ("simulator", "predictor"), "/diagnostics")
        state = m["/cargo/1/state"]
        check(state["hold_index"] == 1 and 0 <= state["liquefied_fraction"] <= 1, "/cargo/1/state: %s" % state)
        forecast = m["/cargo/forecast"]
        check(forecast["horizon"] == 20 and len(forecast["times"]) == len(forecast["liquefied_fraction_p50"]) > 0,
              "/cargo/forecast: %s" % forecast)

        hz.stop()
        rates = [float(line.split()[-1]) for line in hz.output().splitlines() if line.startswith("average rate:")]
        check(len(rates) >= 3, "rostopic hz printed no rate", hz)
        steady = sorted(rates[1:])[len(rates[1:]) // 2]
        check(80 <= steady <= 120, "rostopic hz /hull/imu: median %.1f Hz, the scene's IMU is 100 Hz" % steady, hz)

        # `rosbag record` forwards SIGINT to its recorder and returns at once; the bag is
        # complete when that recorder has closed it (renamed from .bag.active), so wait for it.
        recorders = record.children()
        check(record.stop(20) == 0, "rosbag record did not stop on SIGINT", record)
        check(wait_for_exit(recorders, 60), "the recorder did not close its bag within 60 s", record)
        check(os.path.exists(bag), "rosbag record did not write its bag", record)
        check_bags(env, bag, os.path.join(source, "bags", "building_liquefaction.bag"))
    finally:
        for p in reversed(procs):
            p.stop(20 if p is core else 10)
    print("ros tools ok: %d topics echoed, /hull/imu at %.1f Hz, bags read" % (len(m), steady))


def check_bags(env, recorded, committed):
    """The rosbag Python API with the generated classes, found through setup.bash's PYTHONPATH."""
    sys.path[:0] = env["PYTHONPATH"].split(":")
    import rosbag
    import holdwatch_msgs.msg as hm

    classes = {"holdwatch_msgs/CargoState": hm.CargoState, "holdwatch_msgs/CargoForecast": hm.CargoForecast,
               "holdwatch_msgs/StabilityWarning": hm.StabilityWarning, "holdwatch_msgs/Truth": hm.Truth}

    def read(path, topics):
        out = {}
        with rosbag.Bag(path) as b:
            for topic, (datatype, data, md5, _, _), _ in b.read_messages(topics=topics, raw=True):
                cls = classes[datatype]
                check(md5 == cls._md5sum, "%s in %s: MD5 %s, the generated class has %s" % (topic, path, md5,
                                                                                             cls._md5sum))
                msg = cls()
                msg.deserialize(data)
                out.setdefault(topic, []).append(msg)
        return out

    got = read(recorded, ["/cargo/1/state", "/cargo/forecast", "/stability/warning"])
    states = got.get("/cargo/1/state", [])
    check(len(states) >= DURATION_S // 2, "recorded %d cargo states in %d s" % (len(states), DURATION_S))
    stamps = [s.header.stamp.to_sec() for s in states]
    check(stamps == sorted(stamps) and stamps[-1] > DURATION_S - 5, "cargo state stamps %s" % stamps[-3:])
    check(all(s.hold_index == 1 and 0 <= s.liquefied_fraction <= 1 for s in states), "cargo state values")
    check(all(s.ensemble_members >= 1 and s.saturation_spread >= 0 and
              s.liquefied_fraction_p10 <= s.liquefied_fraction_p50 <= s.liquefied_fraction_p90 and
              s.cargo_moment_p10 <= s.cargo_moment_p50 <= s.cargo_moment_p90 for s in states),
          "cargo state ensemble: members %d, liquefied fraction p10/p50/p90 %s"
          % (states[-1].ensemble_members, (states[-1].liquefied_fraction_p10, states[-1].liquefied_fraction_p50,
                                          states[-1].liquefied_fraction_p90)))
    check(len(got.get("/cargo/forecast", [])) >= 2, "recorded forecasts")
    check(any(w.alert_id == 9201 for w in got.get("/stability/warning", [])), "recorded warnings")

    truth = read(committed, ["/truth/state"])["/truth/state"]
    at = {round(t.header.stamp.to_sec(), 1): t.holds[0].liquefied_fraction for t in truth}
    check(0.03 <= at[20.0] <= 0.05 and 0.69 <= truth[-1].holds[0].liquefied_fraction <= 0.73,
          "building_liquefaction: liquefied %.3f at 20 s, %.3f at the end (README: 4 %%, 71 %%)"
          % (at[20.0], truth[-1].holds[0].liquefied_fraction))


if __name__ == "__main__":
    try:
        run(os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2]))
    except Failure as e:
        print("FAILED: %s" % e)
        sys.exit(1)
