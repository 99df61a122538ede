# cmake -DQEMU=qemu-system-arm -DELF=bench.elf -DSIZE=arm-none-eabi-size [-DMAP=bench.map]
#       -DOUT=bench_output.txt -P run_firmware_bench.cmake
# Test firmware_qemu_bench: prints text/data/bss of the firmware (and the share of the imucal
# runtime + common objects, from the link map), runs it on QEMU mps2-an386 with
# -icount shift=10,align=off,sleep=off (SysTick then counts executed instructions, exactly and
# repeatably), saves the semihosting output to OUT for firmware_parity, prints the figures, and
# fails on a non-zero exit status or a missing figure.
foreach(v QEMU ELF SIZE OUT)
  if(NOT ${v})
    message(FATAL_ERROR "run_firmware_bench: -D${v}= is required")
  endif()
endforeach()

execute_process(COMMAND ${SIZE} --format=berkeley ${ELF} OUTPUT_VARIABLE size_out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${SIZE} ${ELF} failed")
endif()
message("arm-none-eabi-size ${ELF}:\n${size_out}")

# The runtime's own footprint: kept input sections of libimucal_runtime.a / libimucal_common.a.
if(MAP AND EXISTS ${MAP})
  file(STRINGS ${MAP} map_lines)
  set(in_map OFF)
  set(prev "")
  foreach(kind text data bss)
    set(rt_${kind} 0)
  endforeach()
  foreach(line IN LISTS map_lines)
    if(line MATCHES "^Linker script and memory map")
      set(in_map ON)
    elseif(in_map AND line MATCHES "libimucal_(runtime|runtime_classical|common)\\.a\\(")
      if(line MATCHES "^ (\\.[^ ]+) +0x[0-9a-f]+ +0x([0-9a-f]+) ")
        set(sec ${CMAKE_MATCH_1})
        set(hex ${CMAKE_MATCH_2})
      elseif(line MATCHES "^ +0x[0-9a-f]+ +0x([0-9a-f]+) ")
        set(hex ${CMAKE_MATCH_1})
        set(sec "")
        if(prev MATCHES "^ (\\.[^ ]+)$")
          set(sec ${CMAKE_MATCH_1})
        endif()
      else()
        set(sec "")
      endif()
      if(sec MATCHES "^\\.(text|rodata)")
        set(kind text)
      elseif(sec MATCHES "^\\.data")
        set(kind data)
      elseif(sec MATCHES "^\\.bss")
        set(kind bss)
      else()
        set(kind "")
      endif()
      if(kind)
        math(EXPR rt_${kind} "${rt_${kind}} + 0x${hex}")
      endif()
    endif()
    set(prev "${line}")
  endforeach()
  message("imucal runtime+common objects in the firmware (after --gc-sections): "
          "text ${rt_text} data ${rt_data} bss ${rt_bss} bytes")
endif()

execute_process(
  COMMAND ${QEMU} -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial none
          -chardev stdio,id=semi0 -semihosting-config enable=on,target=native,chardev=semi0
          -icount shift=10,align=off,sleep=off -kernel ${ELF}
  INPUT_FILE /dev/null OUTPUT_FILE ${OUT} ERROR_VARIABLE qemu_err RESULT_VARIABLE rc TIMEOUT 120)
file(STRINGS ${OUT} lines)
set(samples 0)
foreach(line IN LISTS lines)
  if(line MATCHES "^sample ")
    math(EXPR samples "${samples} + 1")
    if(samples LESS_EQUAL 2)
      message("${line}")
    endif()
  else()
    message("${line}")
  endif()
endforeach()
message("(${samples} sample lines in ${OUT})")
if(qemu_err)
  message("qemu stderr: ${qemu_err}")
endif()
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "firmware_qemu_bench: QEMU/firmware exit status ${rc}")
endif()
file(READ ${OUT} text)
set(required
  "runtime_size [0-9]+"
  "load 0 ok"
  "stack_load [0-9]+"
  "insns_per_sample min [0-9]+ median [0-9]+ max [0-9]+ samples [0-9]+"
  "stack_correct [0-9]+"
  "c_api ok"
  "c_api_meta ok"
  "runtime_ram [0-9]+"
  "stack_high_water [0-9]+ of [0-9]+"
  "status 0")
foreach(re IN LISTS required)
  if(NOT text MATCHES "(^|\n)${re}")
    message(FATAL_ERROR "firmware_qemu_bench: figure missing from the firmware output: '${re}'")
  endif()
endforeach()
if(samples EQUAL 0)
  message(FATAL_ERROR "firmware_qemu_bench: no sample lines")
endif()
# The painted stack must keep a margin: a high-water mark within 10 % of the reserve means the
# run came close to (or past) the stack's end (IMUCAL_FIRMWARE_STACK_SIZE).
string(REGEX MATCH "stack_high_water ([0-9]+) of ([0-9]+)" _ "${text}")
math(EXPR limit "${CMAKE_MATCH_2} * 9 / 10")
if(CMAKE_MATCH_1 GREATER limit)
  message(FATAL_ERROR "firmware_qemu_bench: stack high-water ${CMAKE_MATCH_1} of ${CMAKE_MATCH_2} bytes")
endif()
