/* udp_arm_driver: the example arm's driver in C99, on the C ABI's plant node kit
 * (subtask_plant_node_run): two callbacks, the kit brings the rest. It speaks the protocol of
 * udp_arm_protocol.h to udp_arm_device on 127.0.0.1:$SUBTASK_UDP_ARM_PORT, as udp_arm_node (C++)
 * does; `subtask run --plant udp_arm_driver` runs it as the plant. */
#define _POSIX_C_SOURCE 200809L
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include "subtask.h"
#include "udp_arm_protocol.h"

typedef struct {
  int fd;
  uint64_t newest, sent;
} arm;

static void send_command(arm* a, int joints, const double* tau) {
  udp_arm_command c;
  memset(&c, 0, sizeof c);
  c.magic = UDP_ARM_COMMAND_MAGIC;
  c.joints = (uint32_t)joints;
  c.seq = ++a->sent;
  c.brake = tau == NULL;
  if (tau) memcpy(c.tau, tau, (size_t)joints * sizeof(double));
  send(a->fd, &c, sizeof c, 0); /* a lost datagram is the protocol's to survive */
}

/* The newest state by the deadline; 1 if one came. Until the first, it asks with a brake. */
static int wait_cycle(void* user, double timeout_s, int joints, double* q, double* qd) {
  arm* a = user;
  int waited_ms = 0;
  if (joints > UDP_ARM_MAX_JOINTS) {
    fprintf(stderr, "udp_arm_driver: the udp arm carries at most %d joints, the robot has %d\n", UDP_ARM_MAX_JOINTS, joints);
    return 0;
  }
  for (;;) {
    udp_arm_state s;
    const ssize_t n = recv(a->fd, &s, sizeof s, MSG_DONTWAIT);
    if (n == (ssize_t)sizeof s && s.magic == UDP_ARM_STATE_MAGIC && s.joints == (uint32_t)joints &&
        s.seq > a->newest) {
      struct pollfd more = {a->fd, POLLIN, 0};
      a->newest = s.seq;
      memcpy(q, s.q, (size_t)joints * sizeof(double));
      memcpy(qd, s.qd, (size_t)joints * sizeof(double));
      if (poll(&more, 1, 0) > 0) continue; /* a newer one is queued behind it */
      return 1;
    }
    if (n >= 0) continue;
    if (waited_ms >= timeout_s * 1000.0) return 0;
    if (a->newest == 0 && waited_ms % 50 == 0) send_command(a, joints, NULL); /* tells the device where we are */
    {
      struct pollfd wait = {a->fd, POLLIN, 0};
      poll(&wait, 1, 1);
    }
    ++waited_ms;
  }
}

static void command(void* user, int joints, const double* tau) { send_command(user, joints, tau); }

int main(int argc, char** argv) {
  const char* port = getenv("SUBTASK_UDP_ARM_PORT");
  struct sockaddr_in device;
  arm a = {-1, 0, 0};
  subtask_device d = {&a, "the udp arm (C driver)", wait_cycle, command};
  int code;
  if (!port || atoi(port) < 1 || atoi(port) > 65535) {
    fprintf(stderr, "udp_arm_driver: SUBTASK_UDP_ARM_PORT must name the udp_arm_device's port on 127.0.0.1\n");
    return 2;
  }
  memset(&device, 0, sizeof device);
  device.sin_family = AF_INET;
  device.sin_port = htons((uint16_t)atoi(port));
  device.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.fd = socket(AF_INET, SOCK_DGRAM, 0);
  if (a.fd < 0 || connect(a.fd, (struct sockaddr*)&device, sizeof device) != 0) {
    perror("udp_arm_driver");
    return 1;
  }
  code = subtask_plant_node_run(argc, argv, &d);
  close(a.fd);
  return code;
}
