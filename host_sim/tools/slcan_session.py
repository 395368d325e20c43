#!/usr/bin/env python3
"""Real-client sessions over SLCAN on a pseudo-terminal (run by `make slcan-session`).

imuq-sim plays the IMU module in real time on `--slcan pty:LINK` (it creates the pty and
links its other side as LINK); the real client opens LINK like a USB-CAN adapter:

dronecan: a `dronecan` node (the package's own SLCAN driver, which waits for the adapter's
  acknowledgements) receives uavcan.equipment.ahrs.Solution and uavcan.protocol.NodeStatus
  from imuq-sim --protocol dronecan, and asks uavcan.protocol.GetNodeInfo of node 42: the
  answer must name the node and carry its version.
canopen: a `canopen` master (python-can's slcan interface) resets the node's communication
  and sees the boot-up, reads 0x1018 and every configuration object of docs/imuq.eds by SDO
  and compares it with the EDS, gets the documented abort for a missing object, starts the
  node with NMT, changes the producer heartbeat by SDO and measures it, reads the TPDO
  configuration by SDO and receives the TPDOs at their event-timer rates, re-maps TPDO1's
  event timer with the CiA 301 procedure (PdoMap.save) and measures the new rate, stops the
  node and sees the TPDOs stop.

Usage: slcan_session.py --sim build/bin/imuq-sim --eds docs/imuq.eds --dir build/slcan
       [--only dronecan|canopen]. Exit status 0 when every check passed."""
import argparse
import os
import subprocess
import sys
import time

RATE_TOL = 0.35  # a shared 2-core CI machine: the simulated module runs in real time


class Session:
    def __init__(self, sim, protocol, link, duration):
        if os.path.lexists(link):
            os.unlink(link)
        self.proc = subprocess.Popen([sim, "--protocol", protocol, "--slcan", "pty:" + link,
                                      "--realtime", "--duration", str(duration), "--quiet"],
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        deadline = time.time() + 10
        while not os.path.exists(link):
            if time.time() > deadline or self.proc.poll() is not None:
                raise RuntimeError("imuq-sim did not create %s: %s" % (link, self.proc.stderr.read()))
            time.sleep(0.05)

    def stop(self):
        if self.proc.poll() is None:
            self.proc.terminate()
            try:
                self.proc.wait(5)
            except subprocess.TimeoutExpired:
                self.proc.kill()
                self.proc.wait()


def check(problems, cond, what):
    print("  %s %s" % ("ok  " if cond else "FAIL", what))
    if not cond:
        problems.append(what)


def dronecan_session(a, problems):
    import dronecan
    link = os.path.join(a.dir, "dronecan.pty")
    s = Session(a.sim, "dronecan", link, 40)
    print("== dronecan %s node on SLCAN %s" % (dronecan.__version__, link))
    got = {"solution": [], "status": [], "info": None}
    node = None
    try:
        node = dronecan.make_node("slcan:" + link, node_id=10, bitrate=500000, baudrate=115200)
        node.add_handler(dronecan.uavcan.equipment.ahrs.Solution,
                         lambda e: got["solution"].append((time.time(), e.message)))
        node.add_handler(dronecan.uavcan.protocol.NodeStatus,
                         lambda e: got["status"].append((time.time(), e.message, e.transfer.source_node_id)))

        def on_info(e):
            if e is not None:  # None: this request timed out
                got["info"] = e

        t0 = time.time()
        while time.time() - t0 < 1.0:
            node.spin(0.1)
        # The package's default request timeout is 1 s; with ~870 frames/s decoded in Python
        # (and the handlers above) the answer can wait behind a backlog on a loaded machine, so
        # give it 5 s, and retry once as a client would.
        for _ in range(2):
            node.request(dronecan.uavcan.protocol.GetNodeInfo.Request(), 42, on_info, timeout=5)
            t1 = time.time()
            while time.time() - t1 < 5.5 and got["info"] is None:
                node.spin(0.1)
            if got["info"] is not None and got["info"].response is not None:
                break
        while time.time() - t0 < 4.0:
            node.spin(0.1)
    finally:
        if node is not None:
            node.close()
        s.stop()
    sol = got["solution"]
    span = (sol[-1][0] - sol[0][0]) if len(sol) > 1 else 0.0
    rate = (len(sol) - 1) / span if span > 0 else 0.0
    # The dronecan package decodes every frame in Python (Solution, RawIMU, Mag: ~870 frames/s);
    # on a loaded machine it falls behind, so only reception is required here, the rate is shown.
    check(problems, len(sol) > 50,
          "ahrs.Solution received: %d, %.0f /s (imuq-sim sends 100 /s)" % (len(sol), rate))
    if sol:
        q = list(sol[-1][1].orientation_xyzw)
        n = sum(x * x for x in q) ** 0.5
        check(problems, abs(n - 1.0) < 2e-3, "last Solution orientation has norm %.4f" % n)
    st = got["status"]
    check(problems, len(st) >= 2 and all(src == 42 for _, _, src in st),
          "NodeStatus received from node 42: %d" % len(st))
    if len(st) >= 2:
        check(problems, st[-1][1].uptime_sec >= st[0][1].uptime_sec and st[-1][1].mode == 0,
              "NodeStatus uptime %d -> %d s, mode %d" % (st[0][1].uptime_sec, st[-1][1].uptime_sec,
                                                         st[-1][1].mode))
    info = got["info"]
    info = info if (info is not None and info.response is not None) else None
    check(problems, info is not None, "GetNodeInfo answered by node 42")
    if info is not None:
        r = info.response
        name = bytes(r.name).decode()
        check(problems, name == "org.imuq.ahrs" and info.transfer.source_node_id == 42,
              "GetNodeInfo: name %r, software %d.%d, uptime %d s" % (
                  name, r.software_version.major, r.software_version.minor, r.status.uptime_sec))


def canopen_session(a, problems):
    import canopen
    link = os.path.join(a.dir, "canopen.pty")
    s = Session(a.sim, "canopen", link, 60)
    print("== canopen %s master on SLCAN %s" % (canopen.__version__, link))
    network = canopen.Network()
    try:
        network.connect(interface="slcan", channel=link, bitrate=500000, sleep_after_open=0.1)
        node = canopen.RemoteNode(10, a.eds)
        network.add_node(node)
        hb = []
        network.subscribe(0x70A, lambda cid, data, ts: hb.append((time.time(), bytes(data))))
        time.sleep(0.3)
        node.nmt.send_command(0x82)  # reset communication
        try:
            node.nmt.wait_for_bootup(5)
            booted = True
        except Exception:
            booted = False
        check(problems, booted, "NMT reset communication -> boot-up message")
        check(problems, node.sdo[0x1018][2].raw == 0x494D5551,
              "SDO upload 0x1018:02 product code = 0x%08X" % node.sdo[0x1018][2].raw)
        mism = []
        nobj = 0
        for obj in node.object_dictionary.values():
            if obj.index >= 0x2000:
                continue
            entries = [obj] if not hasattr(obj, "subindices") else list(obj.values())
            for e in entries:
                nobj += 1
                want = e.default
                got = node.sdo.upload(obj.index, e.subindex if hasattr(obj, "subindices") else 0)
                value = int.from_bytes(got, "little")
                if value != want or len(got) * 8 != len(e):
                    mism.append("0x%04X:%d device %r EDS %r" % (obj.index, e.subindex, got, want))
        check(problems, not mism, "every EDS configuration entry (%d) read back equal by SDO%s" % (
            nobj, "" if not mism else ": " + "; ".join(mism[:4])))
        try:
            node.sdo.upload(0x3000, 0)
            code = None
        except canopen.SdoAbortedError as e:
            code = e.code
        check(problems, code == 0x06020000, "SDO upload 0x3000 aborted with 0x%08X" % (code or 0))
        try:
            node.sdo[0x1000].raw = 1
            code = None
        except canopen.SdoAbortedError as e:
            code = e.code
        check(problems, code == 0x06010002, "SDO download to 0x1000 aborted with 0x%08X" % (code or 0))
        node.sdo[0x1017].raw = 200
        check(problems, node.sdo[0x1017].raw == 200, "SDO download 0x1017 = 200 ms")
        hb.clear()
        time.sleep(2.1)
        gaps = [t2 - t1 for (t1, _), (t2, _) in zip(hb, hb[1:])]
        mean = sum(gaps) / len(gaps) if gaps else 0.0
        check(problems, len(hb) >= 8 and abs(mean - 0.2) <= 0.2 * RATE_TOL,
              "heartbeat every %.0f ms after the change (%d in 2.1 s)" % (mean * 1000, len(hb)))
        node.tpdo.read()
        counts = {k: [] for k in range(1, 5)}
        for k in range(1, 5):
            node.tpdo[k].add_callback(lambda m, k=k: counts[k].append(time.time()))
        node.nmt.state = "OPERATIONAL"
        time.sleep(0.3)
        check(problems, hb and hb[-1][1] == b"\x05", "NMT start -> heartbeat state operational")
        for k in counts:
            counts[k].clear()
        time.sleep(2.0)
        for k in range(1, 5):
            ev = node.tpdo[k].event_timer
            want = 1000.0 / ev
            ts = counts[k]
            rate = (len(ts) - 1) / (ts[-1] - ts[0]) if len(ts) > 2 else 0.0
            check(problems, abs(rate - want) <= want * RATE_TOL,
                  "TPDO%d (COB-ID 0x%03X, event timer %d ms read by SDO): %.1f /s, %d received" % (
                      k, node.tpdo[k].cob_id, ev, rate, len(ts)))
        q = [node.tpdo[1][i].phys for i in range(4)]
        n = sum(x * x for x in q) ** 0.5
        check(problems, abs(n - 1.0) < 1e-3, "TPDO1 quaternion norm %.5f (EDS factors)" % n)
        node.tpdo[1].event_timer = 50
        node.tpdo[1].save()
        check(problems, node.sdo[0x1800][5].raw == 50, "PdoMap.save: TPDO1 event timer 50 ms")
        time.sleep(0.2)
        counts[1].clear()
        time.sleep(2.0)
        ts = counts[1]
        rate = (len(ts) - 1) / (ts[-1] - ts[0]) if len(ts) > 2 else 0.0
        check(problems, abs(rate - 20.0) <= 20.0 * RATE_TOL, "TPDO1 after the re-map: %.1f /s" % rate)
        node.nmt.state = "STOPPED"
        time.sleep(0.3)
        for k in counts:
            counts[k].clear()
        time.sleep(0.5)
        check(problems, all(not counts[k] for k in counts) and hb[-1][1] == b"\x04",
              "NMT stop: no TPDO, heartbeat state stopped")
    finally:
        network.disconnect()
        s.stop()


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sim", required=True)
    ap.add_argument("--eds", required=True)
    ap.add_argument("--dir", required=True)
    ap.add_argument("--only")
    a = ap.parse_args()
    os.makedirs(a.dir, exist_ok=True)
    problems = []
    if a.only in (None, "dronecan"):
        dronecan_session(a, problems)
    if a.only in (None, "canopen"):
        canopen_session(a, problems)
    print("slcan session: %s" % ("PASS" if not problems else "FAIL (%d problems)" % len(problems)))
    return 0 if not problems else 1


if __name__ == "__main__":
    sys.exit(main())
