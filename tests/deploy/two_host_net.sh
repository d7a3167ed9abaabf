#!/usr/bin/env bash
# Two test hosts on one machine: network namespaces "pasillo-companion" and
# "pasillo-ground" joined by a veth pair, 10.77.0.1/24 and 10.77.0.2/24, each
# with its own loopback. The addresses exist only inside the two namespaces
# (nothing is routed out; the namespaces have no other interface).
#   two_host_net.sh up              create (replacing stale ones)
#   two_host_net.sh down            delete
#   two_host_net.sh loss PERCENT    drop PERCENT % of the packets leaving each
#                                   end of the veth (0 removes the loss)
#   two_host_net.sh counters        packets dropped so far by the loss rules, per
#                                   namespace (egress) for IP fragments and whole datagrams
# Loss uses `tc qdisc netem loss` when the kernel has sch_netem, else an
# nftables rule with a random number (`numgen random mod 100 < PERCENT drop`)
# on the veth's egress in each namespace: the same independent per-packet loss.
set -euo pipefail

readonly companion=pasillo-companion ground=pasillo-ground
readonly companion_ip=10.77.0.1 ground_ip=10.77.0.2

need() { command -v "$1" >/dev/null || { echo "two_host_net.sh: $1 is not installed" >&2; exit 2; }; }

down() {
  ip netns del "$companion" 2>/dev/null || true
  ip netns del "$ground" 2>/dev/null || true
}

up() {
  need ip
  [ "$(id -u)" -eq 0 ] || { echo "two_host_net.sh: needs root (ip netns add)" >&2; exit 2; }
  down
  ip netns add "$companion"
  ip netns add "$ground"
  ip link add pasillo-c type veth peer name pasillo-g netns "$ground"
  ip link set pasillo-c netns "$companion"
  ip -n "$companion" addr add "$companion_ip/24" dev pasillo-c
  ip -n "$ground" addr add "$ground_ip/24" dev pasillo-g
  for ns in "$companion" "$ground"; do ip -n "$ns" link set lo up; done
  ip -n "$companion" link set pasillo-c up
  ip -n "$ground" link set pasillo-g up
}

has_netem() {
  ip netns exec "$companion" tc qdisc add dev pasillo-c root netem loss 0% 2>/dev/null &&
    ip netns exec "$companion" tc qdisc del dev pasillo-c root 2>/dev/null
}

loss() {
  local percent=$1
  [[ "$percent" =~ ^[0-9]+$ ]] && [ "$percent" -le 100 ] ||
    { echo "two_host_net.sh: loss '$percent' is not a percentage 0..100" >&2; exit 2; }
  for pair in "$companion:pasillo-c" "$ground:pasillo-g"; do
    local ns=${pair%%:*} dev=${pair##*:}
    ip netns exec "$ns" tc qdisc del dev "$dev" root 2>/dev/null || true
    ip netns exec "$ns" nft delete table netdev pasillo_loss 2>/dev/null || true
    [ "$percent" -eq 0 ] && continue
    if has_netem; then
      ip netns exec "$ns" tc qdisc add dev "$dev" root netem loss "$percent%"
    else
      need nft
      # The same rule for IP fragments (pieces of a large sample: a scan) and for
      # whole datagrams (commands, heartbeats, ACKNACKs, discovery), counted apart.
      ip netns exec "$ns" nft -f - <<NFT
table netdev pasillo_loss {
  chain egress {
    type filter hook egress device "$dev" priority 0; policy accept;
    ip frag-off & 0x3fff != 0 goto fragments
    goto datagrams
  }
  chain fragments {
    numgen random mod 100 < $percent counter drop
    counter accept
  }
  chain datagrams {
    numgen random mod 100 < $percent counter drop
    counter accept
  }
}
NFT
    fi
  done
  if has_netem; then echo "loss $percent% (tc netem)"; else echo "loss $percent% (nftables numgen)"; fi
}

# "dropped D of N" for one chain of the loss table in namespace $1.
chain_counts() {
  local counts
  counts=$(ip netns exec "$1" nft list chain netdev pasillo_loss "$2" 2>/dev/null |
    grep -o 'counter packets [0-9]*' | grep -o '[0-9]*$' | tr '\n' ' ')
  read -r dropped passed <<<"$counts"
  echo "$2 dropped ${dropped:-0} of $((${dropped:-0} + ${passed:-0}))"
}

# The namespace's UDP receive-buffer overflows (datagrams a busy process did not
# read in time: loss that is not the rule's) since the namespaces were made.
udp_counts() {
  ip netns exec "$1" awk '/^Udp:/ { if (n++) print "udp rcvbuf_errors " $6 }' /proc/net/snmp
}

counters() {
  for pair in "$companion:pasillo-c" "$ground:pasillo-g"; do
    local ns=${pair%%:*} dev=${pair##*:} netem
    netem=$(ip netns exec "$ns" tc -s qdisc show dev "$dev" 2>/dev/null | grep -A1 netem |
      grep -o 'Sent [0-9]* bytes [0-9]* pkt (dropped [0-9]*' || true)
    if [ -n "$netem" ]; then
      read -r _ _ _ sent _ _ dropped <<<"${netem//[(,]/ }"
      echo "$ns egress (tc netem): dropped $dropped of $((sent + dropped)), $(udp_counts "$ns")"
    else
      echo "$ns egress: $(chain_counts "$ns" fragments), $(chain_counts "$ns" datagrams), $(udp_counts "$ns")"
    fi
  done
}

case "${1:-}" in
  up) up ;;
  down) down ;;
  loss) loss "${2:?percent}" ;;
  counters) counters ;;
  *) echo "usage: two_host_net.sh up|down|loss PERCENT|counters" >&2; exit 2 ;;
esac
