/* The example arm's wire protocol (C99 and C++): one UDP datagram each way per cycle, on
 * loopback, in host byte order (the device and its driver share a host). The device sends a
 * udp_arm_state every cycle to the address its newest udp_arm_command came from; the driver
 * sends a udp_arm_command each cycle. Sequence numbers count from 1; a gap is a lost datagram. */
#ifndef UDP_ARM_PROTOCOL_H
#define UDP_ARM_PROTOCOL_H

#include <stdint.h>

#define UDP_ARM_STATE_MAGIC 0x53544154u   /* "STAT" */
#define UDP_ARM_COMMAND_MAGIC 0x434d4e44u /* "CMND" */
#define UDP_ARM_MAX_JOINTS 16

typedef struct {
  uint32_t magic; /* UDP_ARM_STATE_MAGIC */
  uint32_t joints;
  uint64_t seq;    /* the device's cycle */
  uint32_t braked; /* 1: the brakes hold every joint (before the first command, or after the
                      device stopped on its own) */
  uint32_t reserved;
  double q[UDP_ARM_MAX_JOINTS];  /* [rad] */
  double qd[UDP_ARM_MAX_JOINTS]; /* [rad/s] */
} udp_arm_state;

typedef struct {
  uint32_t magic; /* UDP_ARM_COMMAND_MAGIC */
  uint32_t joints;
  uint64_t seq;   /* the driver's count */
  uint32_t brake; /* 1: lock every joint (tau is not used) */
  uint32_t reserved;
  double tau[UDP_ARM_MAX_JOINTS]; /* [N m] */
} udp_arm_command;

#endif /* UDP_ARM_PROTOCOL_H */
