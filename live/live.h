// Live play (docs/live.md): the real-time loop that ticks the strategy core on FIRASim vision
// and VSSReferee commands, and sends wheel commands to FIRASim or to the robots' radio
// (docs/radio.md), recording the match like a simulated one. What the module offers:
#pragma once
#include "live/command_output.h"       // where commands go (the loop's only view of outputs)
#include "live/endpoint.h"             // ADDR:PORT from the command line
#include "live/firasim_output.h"       // commands to FIRASim over UDP
#include "live/live_loop.h"            // run_live: the loop, its settings and its summary
#include "live/live_metadata.h"        // the metadata of a live match log
#include "live/protocol_codec.h"       // protobuf <-> plain structs, garbage refused with a reason
#include "live/radio_packet.h"         // the radio's packet, its CRC and a stream parser
#include "live/realtime_priority.h"    // SCHED_FIFO for the loop's thread
#include "live/serial_radio_output.h"  // commands to the radio over a serial port
#include "live/signal_watch.h"         // SIGINT and SIGTERM as a file descriptor
#include "live/wire_messages.h"        // the protocols' datagrams as plain structs
