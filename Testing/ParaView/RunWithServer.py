"""Runs a pvpython client script against a pvserver started for it.

    RunWithServer.py --pvserver PATH --pvpython PATH [--mpiexec PATH --np N]
                     [--timeout SECONDS] client.py

The server listens on a free port with a random connect id (so no other
client can take it); the client gets MESHSEG_SERVER_PORT and
MESHSEG_SERVER_RANKS and runs with that connect id. The server is always
stopped at the end, whatever happens, and every step has a time limit so
that a hung server or client cannot hang the test. Exit code: the client's,
or 1 when the server does not start or something times out.
"""
import argparse
import os
import random
import signal
import socket
import subprocess
import sys
import threading
import time


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("", 0))
        return s.getsockname()[1]


class Server:
    """A pvserver (or `mpiexec -n N pvserver`) in its own process group."""

    def __init__(self, command, env):
        self.lines = []
        self.listening = threading.Event()
        self.process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                        stdin=subprocess.DEVNULL, env=env, text=True,
                                        errors="replace", start_new_session=True)
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self):
        for line in self.process.stdout:
            self.lines.append(line)
            if "Accepting connection(s)" in line:
                self.listening.set()

    def wait_listening(self, timeout):
        """True once the server listens; False if it exits or times out."""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            if self.listening.wait(0.2):
                return True
            if self.process.poll() is not None:
                return False
        return False

    def stop(self, grace):
        """Lets the server end by itself (it does when its client leaves), then ends it."""
        try:
            self.process.wait(grace)
        except subprocess.TimeoutExpired:
            for sig, wait in ((signal.SIGTERM, 5), (signal.SIGKILL, 5)):
                try:
                    os.killpg(self.process.pid, sig)
                except ProcessLookupError:
                    break
                try:
                    self.process.wait(wait)
                    break
                except subprocess.TimeoutExpired:
                    continue
        self.reader.join(5)
        return self.process.returncode


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--pvserver", required=True)
    parser.add_argument("--pvpython", required=True)
    parser.add_argument("--mpiexec", help="run the server under MPI with --np processes")
    parser.add_argument("--np", type=int, default=1)
    parser.add_argument("--timeout", type=float, default=120, help="seconds for the client")
    parser.add_argument("client")
    args = parser.parse_args()

    env = dict(os.environ)
    if args.mpiexec:
        # Open MPI refuses root without these, and fewer cores than ranks
        # without oversubscription (other MPIs ignore the variables).
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT", "1")
        env.setdefault("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        env.setdefault("OMPI_MCA_rmaps_base_oversubscribe", "1")
    connect_id = random.randint(1, 2**30)
    server = None
    for attempt in range(3):
        port = free_port()
        command = [args.pvserver, "--server-port=%d" % port, "--connect-id=%d" % connect_id,
                   "--force-offscreen-rendering"]
        if args.mpiexec:
            command = [args.mpiexec, "-n", str(args.np)] + command + ["--mpi"]
        print("server:", " ".join(command), flush=True)
        server = Server(command, env)
        if server.wait_listening(60):
            break
        code = server.stop(0)
        sys.stdout.write("".join(server.lines))
        print("server did not start (attempt %d, exit code %s)" % (attempt + 1, code), flush=True)
        server = None
    if server is None:
        return 1

    code = 1
    try:
        env["MESHSEG_SERVER_PORT"] = str(port)
        env["MESHSEG_SERVER_RANKS"] = str(args.np)
        client = [args.pvpython, "--connect-id=%d" % connect_id, "--force-offscreen-rendering",
                  args.client]
        print("client:", " ".join(client), flush=True)
        try:
            code = subprocess.run(client, env=env, stdin=subprocess.DEVNULL,
                                  timeout=args.timeout).returncode
        except subprocess.TimeoutExpired:
            print("client timed out after %g s" % args.timeout, flush=True)
            code = 1
    finally:
        # A server whose client has left ends by itself; one still waiting
        # for a client (the client failed early) is ended sooner.
        server_code = server.stop(15 if code == 0 else 2)
        print("---- server output (exit code %s) ----" % server_code)
        sys.stdout.write("".join(server.lines))
        sys.stdout.flush()
    return code


if __name__ == "__main__":
    sys.exit(main())
