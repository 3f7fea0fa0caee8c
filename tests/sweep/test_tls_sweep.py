"""A sweep to a TLS Dask cluster that requires client certificates (issue 22, item 8).

The test makes a CA and three certificates signed by it (scheduler, worker, client; the
``cryptography`` package of the dev extra), starts ``dask scheduler`` and ``dask worker`` as
separate processes on 127.0.0.1 with them, and runs ``python -m runtime.sweep --scheduler
tls://127.0.0.1:PORT --tls-ca-file ... --tls-cert ... --tls-key ...``: the sweep completes.
The same command without the certificates is refused in one line. Nothing leaves 127.0.0.1.
"""

from __future__ import annotations

import datetime
import ipaddress
import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
BASIN = ROOT / "scenarios" / "paper000" / "sweep_basin.toml"

x509 = pytest.importorskip("cryptography.x509")
from cryptography.hazmat.primitives import hashes, serialization  # noqa: E402
from cryptography.hazmat.primitives.asymmetric import ec  # noqa: E402
from cryptography.x509.oid import NameOID  # noqa: E402


def _name(cn: str):
    return x509.Name([x509.NameAttribute(NameOID.COMMON_NAME, cn)])


def _write(folder: Path, stem: str, cert, key) -> tuple[str, str]:
    crt, pem = folder / f"{stem}.pem", folder / f"{stem}.key"
    crt.write_bytes(cert.public_bytes(serialization.Encoding.PEM))
    pem.write_bytes(key.private_bytes(serialization.Encoding.PEM,
                                      serialization.PrivateFormat.TraditionalOpenSSL,
                                      serialization.NoEncryption()))
    return str(crt), str(pem)


def make_certificates(folder: Path) -> dict[str, tuple[str, str]]:
    """A CA and scheduler, worker and client certificates it signed (for 127.0.0.1)."""
    now = datetime.datetime.now(datetime.timezone.utc)
    ca_key = ec.generate_private_key(ec.SECP256R1())
    ca = (x509.CertificateBuilder().subject_name(_name("nhgen test CA"))
          .issuer_name(_name("nhgen test CA")).public_key(ca_key.public_key())
          .serial_number(x509.random_serial_number())
          .not_valid_before(now - datetime.timedelta(minutes=5))
          .not_valid_after(now + datetime.timedelta(days=1))
          .add_extension(x509.BasicConstraints(ca=True, path_length=None), critical=True)
          .sign(ca_key, hashes.SHA256()))
    out = {"ca": _write(folder, "ca", ca, ca_key)}
    for who in ("scheduler", "worker", "client"):
        key = ec.generate_private_key(ec.SECP256R1())
        cert = (x509.CertificateBuilder().subject_name(_name(f"nhgen test {who}"))
                .issuer_name(ca.subject).public_key(key.public_key())
                .serial_number(x509.random_serial_number())
                .not_valid_before(now - datetime.timedelta(minutes=5))
                .not_valid_after(now + datetime.timedelta(days=1))
                .add_extension(x509.SubjectAlternativeName([
                    x509.DNSName("localhost"),
                    x509.IPAddress(ipaddress.ip_address("127.0.0.1"))]), critical=False)
                .sign(ca_key, hashes.SHA256()))
        out[who] = _write(folder, who, cert, key)
    return out


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def tls_cluster(tmp_path_factory):
    folder = tmp_path_factory.mktemp("tls")
    certs = make_certificates(folder)
    ca = certs["ca"][0]
    port = _free_port()
    address = f"tls://127.0.0.1:{port}"
    env = {**os.environ, "PYTHONPATH": str(ROOT), "DASK_DISTRIBUTED__WORKER__DAEMON": "False"}
    log = open(folder / "cluster.log", "w")  # noqa: SIM115 - closed below
    sched = subprocess.Popen(
        [sys.executable, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1",
         "--port", str(port), "--protocol", "tls", "--no-dashboard", "--tls-ca-file", ca,
         "--tls-cert", certs["scheduler"][0], "--tls-key", certs["scheduler"][1]],
        cwd=folder, env=env, stdout=log, stderr=subprocess.STDOUT)
    deadline = time.time() + 60
    while time.time() < deadline:
        with socket.socket() as s:
            if s.connect_ex(("127.0.0.1", port)) == 0:
                break
        time.sleep(0.2)
    worker = subprocess.Popen(
        [sys.executable, "-m", "distributed.cli.dask_worker", address, "--nworkers", "1",
         "--nthreads", "1", "--no-dashboard", "--host", "127.0.0.1", "--tls-ca-file", ca,
         "--tls-cert", certs["worker"][0], "--tls-key", certs["worker"][1]],
        cwd=folder, env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        yield address, certs, folder
    finally:
        for proc in (worker, sched):
            proc.terminate()
        for proc in (worker, sched):
            try:
                proc.wait(timeout=30)
            except subprocess.TimeoutExpired:
                proc.kill()
        log.close()


def _sweep(args: list[str], cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "runtime.sweep", str(BASIN), "--vary",
                           "x0=-1,0,1", "--duration", "0.2", "--chunk", "2", "--quiet",
                           "--connect-timeout", "20", "--out", str(cwd / "out"), *args],
                          cwd=cwd, capture_output=True, text=True, timeout=300,
                          env={**os.environ, "PYTHONPATH": str(ROOT)})


def test_a_sweep_runs_on_a_tls_cluster_with_client_certificates(tls_cluster, tmp_path):
    address, certs, folder = tls_cluster
    proc = _sweep(["--scheduler", address, "--tls-ca-file", certs["ca"][0], "--tls-cert",
                   certs["client"][0], "--tls-key", certs["client"][1]], tmp_path)
    assert proc.returncode == 0, proc.stderr + (folder / "cluster.log").read_text()[-2000:]
    summary = json.loads((tmp_path / "out" / "sweep" / "sweep_basin" / "summary.json")
                         .read_text())
    assert summary["runs"] == 3 and summary["chunks"] == 2
    assert "warning" not in proc.stderr  # tls:// gets no plain-tcp warning


def test_without_the_certificates_the_tls_scheduler_is_refused_in_one_line(tls_cluster,
                                                                           tmp_path):
    address, _, _ = tls_cluster
    proc = _sweep(["--scheduler", address, "--connect-timeout", "5"], tmp_path)
    assert proc.returncode == 2
    lines = [ln for ln in proc.stderr.splitlines() if ln.strip()]
    assert len(lines) == 1 and lines[0].startswith(f"error: --scheduler '{address}': TLS"), \
        proc.stderr
    assert "--tls-ca-file, --tls-cert, --tls-key" in lines[0]
    assert "Traceback" not in proc.stderr and not (tmp_path / "out").exists()
