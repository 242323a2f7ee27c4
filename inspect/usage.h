#pragma once
// swarm_inspect --help: its commands and options (docs/inspect.md has them
// with real output).

namespace swarm::inspect {

inline constexpr const char* kUsage = R"(usage: swarm_inspect COMMAND [options]

Watches a live swarm's DDS traffic without disturbing it (best-effort
readers only). Commands:
  ls              participants (role, robot, host, pid, process), topics
                  with type names, readers and writers with QoS; flags
                  writers without readers and QoS mismatches
  echo TOPIC      decoded samples of TOPIC (swarm_frame, swarm_motor,
                  swarm_status, swarm_control, swarm_report,
                  swarm_robot_stats, swarm_lockstep, swarm_join,
                  swarm_join_reply, swarm_gossip, swarm_view)
  hz, bw          every topic at once: rate, interval min/max/std, bytes/s,
                  mean and largest sample (the same table)
  links           gossip per (from, to): sent, received, lost, duplicated,
                  reordered, one-way latency (as the robots count them)
  ticks           lockstep wait per tick (frame out to last motor in) as a
                  histogram, the slowest robots, deadlines missed, absent
  robots          one row per robot: tick, evaluations, tau, fitness, cache
                  fill, gossip in/out/lost, rejections by reason
  gossip          the overlay: who exchanged with whom, strongly connected
                  components, in-degrees, item ages, and how fast a new
                  genome spreads (ticks from birth to half, 90% and all of
                  the watched robots)
  record FILE     samples (all topics, or --topic a,b) to FILE, as they
                  travelled (idl/recording.proto; docs/inspect.md)
  replay FILE     a recording back onto --domain (default 0), paced as it
                  was recorded (--rate X: X times as fast; 0: at once), for
                  the other commands to inspect

Options:
  --domain N        the swarm's DDS domain (body N, radio N+1; default 0 or
                    $SWARM_DOMAIN)
  --dds-config FILE Cyclone XML instead of the built-in loopback one
  --multicast       the built-in configuration with multicast on lo
  --secure DIR      a DDS Security swarm's folder (launch/make_security.sh):
                    the inspector presents its `inspect` certificate
  --run NAME        only the swarm of that run name (or $SWARM_RUN;
                    launch/swarm_launch.sh prints it); default: every swarm
                    on the domain
  --seconds S       watch S seconds, print, exit (default: refresh every
                    second until Ctrl-C)
  --json            JSON Lines: one object per line
  --reliable        reliable readers on the body topics: nothing lost, but a
                    slow inspector then holds up the writers (for replays)
  echo: --robot K   only samples about robot K
        --field a.b[,c.d]  only these fields (dotted paths; items.0.robot)
        --count N   stop after N samples
        --csv       one CSV row per sample (header first)
        --genes     gossip with its genes (43 kB a message)
  gossip: --dot FILE  the overlay as Graphviz; --png FILE  rendered (Debian's
                    graphviz, `dot`)
        --receivers K  read the gossip to robots 0..K-1 only (default 10; 0:
                    to every robot): the genome spread is timed on them, at
                    K/N of the cost of reading all the swarm's gossip
        --gossip-groups G  the swarm's robots address gossip in G groups
                    (robot_node --gossip-groups; default their cache size, 20)
  hz, bw, record: --topic a,b  only these topics
  hz, bw: --duty F  read the busy topics (swarm_frame, swarm_motor,
                    swarm_status: every tick; swarm_gossip) for the first F
                    of every 10 s (default 0.1; 1: all the time), their rates
                    from the intervals within those bursts: on a unicast
                    domain each reader of them costs every writer one more
                    send a sample (docs/inspect.md, "Cost")
  replay: --rate X  pace (default 1); --wait-readers S  wait up to S seconds
                    (default 5) for a reader before the first sample; a
                    reliable reader that lags is waited for, up to 30 s a
                    sample, and a sample not written makes the exit status 1
  --help            this text
Exit status: 0 done, 1 no swarm seen (after --seconds, or 10 s) or a DDS
failure, 2 bad arguments.
)";

}  // namespace swarm::inspect
