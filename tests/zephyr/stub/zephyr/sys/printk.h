// Stand-in for <zephyr/sys/printk.h> (see ../kernel.h).
#pragma once
extern "C" void printk(const char* fmt, ...);
