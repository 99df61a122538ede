# cmake -DQEMU=qemu-system-arm -DELF=slots_check.elf -P run_firmware_slots.cmake
# Test firmware_slots_qemu: runs slots_check.elf (target/firmware/slots_main.c: the A/B slots from C
# on a RAM-backed NOR flash) on QEMU mps2-an386 and passes when every step says "ok" and the
# firmware exits 0 with "status 0".
foreach(v QEMU ELF)
  if(NOT ${v})
    message(FATAL_ERROR "run_firmware_slots: -D${v}= is required")
  endif()
endforeach()
execute_process(
  COMMAND ${QEMU} -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none
          -chardev stdio,id=semi0 -semihosting-config enable=on,target=native,chardev=semi0
          -icount shift=10,align=off,sleep=off -kernel ${ELF}
  INPUT_FILE /dev/null OUTPUT_VARIABLE out ERROR_VARIABLE err RESULT_VARIABLE rc TIMEOUT 120)
message("${out}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_slots_qemu: QEMU/firmware exit status ${rc}: ${err}")
endif()
string(REGEX MATCHALL "slots [^\n]* ok\n" steps "${out}")
list(LENGTH steps n)
if(NOT out MATCHES "\nstatus 0\n" OR out MATCHES "FAILED" OR NOT n EQUAL 5)
  message(FATAL_ERROR "firmware_slots_qemu: expected 5 'ok' steps and 'status 0', got ${n}")
endif()
