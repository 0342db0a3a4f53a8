# The figures of bench-asna, measured inside a real asna against the daemon
# at 127.0.0.1:PORT. Usage: asna bench_asna.tcl PORT MODE REGISTRY ?ARG?
#   register N    N agents (half sensors, half skills) from this asna, one by one
#   loop LOGGING  closed loops for 0.5 s: sensor update, one step, the skill's
#                 body run by ASNA-execute, its completion (LOGGING all or off)
# Prints "result KEY VALUE" lines.
lassign $argv port mode registry arg
set host 127.0.0.1

proc now {} { clock microseconds }

switch -- $mode {
  register {
    set half [expr {$arg / 2}]
    set t0 [now]
    for {set i 0} {$i < $half} {incr i} {
      ASNA-become-sensor $host $port $registry p$i T
    }
    for {set i 0} {$i < $half} {incr i} {
      ASNA-become-skill $host $port $registry s$i [list [list p$i T]] [list [list q$i T]] \
          -body {ASNA-skill-completed [self]}
    }
    set s [expr {([now] - $t0) / 1e6}]
    puts "result seconds $s"
  }
  loop {
    set ctl [ASNA-become-unregistered-agent $host $port $registry]
    if {$arg eq "off"} { ASNA-send $ctl "ASNR-set logging off" }
    ASNA-send $ctl "ASNR-set theta 1"
    set light [ASNA-become-sensor $host $port $registry light T]
    ASNA-become-sensor $host $port $registry ready T
    ASNA-become-goal $host $port $registry done T
    set ::done 0
    ASNA-become-skill $host $port $registry act {{ready T}} {{done T}} {} \
        -max-invocations 1000000 -body {ASNA-skill-completed [self]; main {incr ::done}}
    set n 0
    set t0 [now]
    while {[now] - $t0 < 500000} {
      ASNA-set-sensor $light [expr {$n % 2 ? "T" : "F"}]
      ASNA-send $ctl "ASNR-spread-for 1"
      incr n
      # The execute is served while asna waits; wait for the body if it has not run yet.
      while {$::done < $n} { vwait ::done }
    }
    puts "result loops_per_s [expr {$n / (([now] - $t0) / 1e6)}]"
  }
}
