#!/bin/sh
# make test-socketcan: the real SocketCAN round trip of imuq-sim -> vcan0 -> imuq-canrx
# (--strict) and candump -L, classic CAN and CAN FD (host_sim/qemu/socketcan_check.c does the
# work and the checks).
#
#  - On a host whose kernel has AF_CAN and vcan (and we are root or vcan0 exists): run there.
#  - Otherwise boot a Debian kernel under QEMU (TCG) with an initramfs of our own:
#      apt-get download linux-image-<6.1 amd64, non-cloud> and can-utils, dpkg -x them into
#      DIR/pkgs; qemu-system-x86_64 from PATH (else apt-get install -y qemu-system-x86, as
#      root); /init = socketcan_check (static), which loads can-dev, can, can-raw, vcan with
#      finit_module, creates vcan0 over rtnetlink, runs the round trips and reports through
#      isa-debug-exit (QEMU exit status 2*code+1: 1 = pass).
# Usage: test_socketcan.sh DIR   (DIR holds bin/{imuq-sim,imuq-canrx,init} and mkcpio)
set -u
DIR=${1:?usage: test_socketcan.sh DIR}
BIN=$DIR/bin
PKGS=$DIR/pkgs
start=$(date +%s)

say() { echo "test-socketcan: $*"; }
die() { say "FAIL: $*"; exit 1; }

for f in imuq-sim imuq-canrx init; do
    [ -x "$BIN/$f" ] || die "missing $BIN/$f (run through make test-socketcan)"
done

# ---- 1. directly on the host, where it can -------------------------------------------------
host_has_vcan() {
    [ -e /proc/net/can/version ] || [ -d /sys/module/can_raw ] || \
        modprobe -q can_raw 2>/dev/null || return 1
    if ip link show vcan0 >/dev/null 2>&1; then return 0; fi
    [ "$(id -u)" = 0 ] || return 1
    modprobe -q vcan 2>/dev/null
    ip link add dev vcan0 type vcan 2>/dev/null && ip link set up vcan0 2>/dev/null
}
if host_has_vcan; then
    say "the host has AF_CAN and vcan0: running the round trip here"
    mkdir -p "$DIR/host-work"
    cd_bin=$(command -v candump || echo /nonexistent)
    "$BIN/init" --bin "$BIN" --candump "$cd_bin" --iface vcan0 --work "$DIR/host-work"
    rc=$?
    say "host run finished in $(( $(date +%s) - start )) s, exit status $rc"
    [ $rc -eq 0 ] && { say "PASS"; exit 0; }
    die "round trip failed on the host"
fi
say "this kernel has no AF_CAN/vcan: booting a Debian kernel under QEMU"

# ---- 2. packages -------------------------------------------------------------------------------
mkdir -p "$PKGS/dl"
apt_ready() { apt-cache show linux-image-amd64 >/dev/null 2>&1; }
if ! apt_ready; then
    if [ "$(id -u)" = 0 ]; then
        say "apt-get update (package lists missing)"
        apt-get update -qq >/dev/null 2>&1 || true
    fi
fi
if ! ls "$PKGS/kernel/boot/"vmlinuz-* >/dev/null 2>&1; then
    kpkg=$(apt-cache depends linux-image-amd64 2>/dev/null | \
        sed -n 's/^ *Depends: \(linux-image-[0-9][^ ]*-amd64\)$/\1/p' | head -n 1)
    [ -n "$kpkg" ] || die "cannot resolve linux-image-amd64 (apt-cache depends); run apt-get update"
    case $kpkg in *cloud*) die "$kpkg is a cloud image (no CAN modules)";; esac
    say "apt-get download $kpkg"
    (cd "$PKGS/dl" && apt-get download "$kpkg" >/dev/null 2>&1) || die "apt-get download $kpkg failed"
    rm -rf "$PKGS/kernel"
    dpkg -x "$PKGS/dl/$kpkg"_*.deb "$PKGS/kernel" || die "dpkg -x $kpkg failed"
fi
vmlinuz=$(ls "$PKGS/kernel/boot/"vmlinuz-* | head -n 1)
kver=${vmlinuz##*/vmlinuz-}
mods=$PKGS/kernel/lib/modules/$kver/kernel
for m in drivers/net/can/dev/can-dev.ko net/can/can.ko net/can/can-raw.ko drivers/net/can/vcan.ko; do
    [ -f "$mods/$m" ] || die "kernel $kver lacks $m"
done

if [ ! -x "$PKGS/can-utils/usr/bin/candump" ]; then
    say "apt-get download can-utils"
    if (cd "$PKGS/dl" && apt-get download can-utils >/dev/null 2>&1); then
        rm -rf "$PKGS/can-utils"
        dpkg -x "$PKGS/dl/"can-utils_*.deb "$PKGS/can-utils" || true
    fi
fi
candump=$PKGS/can-utils/usr/bin/candump
[ -x "$candump" ] || { candump=$(command -v candump || true); }

QEMU=$(command -v qemu-system-x86_64 || true)
if [ -z "$QEMU" ] && [ "$(id -u)" = 0 ]; then
    say "apt-get install -y qemu-system-x86"
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq qemu-system-x86 >/dev/null 2>&1 || true
    QEMU=$(command -v qemu-system-x86_64 || true)
fi
[ -n "$QEMU" ] || die "qemu-system-x86_64 not found (apt-get install qemu-system-x86)"

# ---- 3. initramfs ------------------------------------------------------------------------------
spec=$DIR/initramfs.spec
{
    echo "dir /dev 0755 0 0"
    echo "nod /dev/console 0600 0 0 c 5 1"
    echo "dir /bin 0755 0 0"
    echo "dir /lib 0755 0 0"
    echo "dir /lib/modules 0755 0 0"
    echo "dir /proc 0755 0 0"
    echo "dir /tmp 1777 0 0"
    echo "file /init $BIN/init 0755 0 0"
    echo "file /bin/imuq-sim $BIN/imuq-sim 0755 0 0"
    echo "file /bin/imuq-canrx $BIN/imuq-canrx 0755 0 0"
    echo "file /lib/modules/can-dev.ko $mods/drivers/net/can/dev/can-dev.ko 0644 0 0"
    echo "file /lib/modules/can.ko $mods/net/can/can.ko 0644 0 0"
    echo "file /lib/modules/can-raw.ko $mods/net/can/can-raw.ko 0644 0 0"
    echo "file /lib/modules/vcan.ko $mods/drivers/net/can/vcan.ko 0644 0 0"
    if [ -n "$candump" ] && [ -x "$candump" ]; then
        # Debian's candump is dynamically linked: bring its loader and libraries along.
        echo "file /bin/candump $candump 0755 0 0"
        made=" /lib "
        for lib in $(ldd "$candump" 2>/dev/null | sed -n 's/.*=> \(\/[^ ]*\).*/\1/p; s/^[[:space:]]*\(\/[^ ]*\) (.*/\1/p'); do
            d=$(dirname "$lib")
            case $made in *" $d "*) ;; *)
                # parent directories first
                p=""
                for part in $(echo "$d" | tr '/' ' '); do
                    p="$p/$part"
                    case $made in *" $p "*) ;; *) echo "dir $p 0755 0 0"; made="$made$p ";; esac
                done;;
            esac
            echo "file $lib $(readlink -f "$lib") 0755 0 0"
        done
    fi
} > "$spec"
"$DIR/mkcpio" "$spec" "$DIR/initramfs.cpio" || die "initramfs"
grep -q "/bin/candump" "$spec" && say "candump from $candump (with its shared libraries) in the guest" \
    || say "candump not available: the guest skips the candump cross-check"

# ---- 4. boot -----------------------------------------------------------------------------------
say "booting $kver under $QEMU (TCG, microvm)"
boot_start=$(date +%s)
timeout 600 "$QEMU" -M microvm,pit=on,pic=on,rtc=on,acpi=off -accel tcg -cpu max -m 256 \
    -nodefaults -nographic -serial stdio -no-reboot \
    -device isa-debug-exit,iobase=0xf4,iosize=1 \
    -kernel "$vmlinuz" -initrd "$DIR/initramfs.cpio" \
    -append "console=ttyS0 quiet panic=-1 reboot=t" </dev/null >"$DIR/console.log" 2>&1
rc=$?
end=$(date +%s)
grep -v -E "^\[ *[0-9]+\.[0-9]+\]" "$DIR/console.log" | tr -d "\r"
say "QEMU exit status $rc (1 = pass), guest run $((end - boot_start)) s, total $((end - start)) s; console: $DIR/console.log"
if [ $rc -eq 1 ] && grep -q "socketcan-check: PASS" "$DIR/console.log"; then
    say "PASS"
    exit 0
fi
[ $rc -eq 124 ] && die "QEMU timed out"
[ $rc -gt 1 ] && [ $((rc % 2)) -eq 1 ] && die "guest check failed with code $(( (rc - 1) / 2 ))"
die "guest did not report (exit status $rc); see $DIR/console.log"
