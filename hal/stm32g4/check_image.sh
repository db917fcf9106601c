#!/usr/bin/env bash
# check_image.sh — static sanity checks of the STM32G474RE image (it cannot be run here: no
# board, no QEMU model). Usage: check_image.sh <elf> [<toolchain prefix, e.g. arm-none-eabi->]
#   1. the ELF entry point is Reset_Handler, and .isr_vector sits at 0x08000000, 472 bytes
#      (16 core + 102 STM32G474 vectors);
#   2. word 0 (initial MSP) = 0x20018000 = top of SRAM1+SRAM2 = __stack_top, 8-byte aligned;
#   3. word 1 = Reset_Handler with the Thumb bit; every other used vector is odd (Thumb), the
#      reserved core slots are 0 (reserved IRQ 85 may point to the default handler); IRQ 18 = ADC1_2_IRQHandler, IRQ 28 = TIM2_IRQHandler;
#   4. no floating-point (VFP) instruction in Reset_Handler before its CPACR store, which comes
#      before its branch to the C start-up;
#   5. no heap: none of malloc/free/_sbrk/printf is linked.
# Prints one line per check and "stm32g4-check: N passed, N failed"; exit status 1 on a failure.
set -u
elf=${1:?usage: check_image.sh <elf> [prefix]}
prefix=${2:-arm-none-eabi-}
nm="${prefix}nm"
objdump="${prefix}objdump"
readelf="${prefix}readelf"
passed=0
failed=0

check() {  # check <description> <condition result 0/1>
    if [ "$2" -eq 0 ]; then
        echo "ok   $1"
        passed=$((passed + 1))
    else
        echo "FAIL $1"
        failed=$((failed + 1))
    fi
}

symbol() {  # address of a symbol, as a decimal number (empty if absent)
    local hex
    hex=$("$nm" "$elf" | awk -v s="$1" '$3 == s { print $1; exit }')
    [ -n "$hex" ] && echo $((16#$hex))
}

# vector table words (little endian) from the section dump
mapfile -t words < <("$objdump" -s -j .isr_vector "$elf" | awk '
    /^ [0-9a-f]+ / { for (i = 2; i <= 5; ++i) if ($i ~ /^[0-9a-f]+$/ && length($i) == 8) {
        w = $i; print substr(w,7,2) substr(w,5,2) substr(w,3,2) substr(w,1,2) } }')
vec() { echo $((16#${words[$1]:-0})); }

# 1. entry point and vector table placement
entry=$("$readelf" -h "$elf" | awk '/Entry point address/ { print $4 }')
reset=$(symbol Reset_Handler)
[ -n "$reset" ] && [ $((entry)) -eq $((reset | 1)) ]; check "ELF entry point is Reset_Handler" $?
read -r addr size < <("$readelf" -SW "$elf" |
                      awk '{ for (i = 1; i < NF; ++i) if ($i == ".isr_vector") { print $(i + 2), $(i + 4); exit } }')
[ "$((16#${addr:-0}))" -eq $((0x08000000)) ]; check ".isr_vector at 0x08000000" $?
[ "$((16#${size:-0}))" -eq 472 ] && [ "${#words[@]}" -eq 118 ]
check ".isr_vector is 118 words (16 core + 102 STM32G474 vectors)" $?

# 2. initial stack pointer
sp=$(vec 0)
top=$(symbol __stack_top)
[ "$sp" -eq $((0x20018000)) ] && [ -n "$top" ] && [ "$sp" -eq "$top" ] && [ $((sp % 8)) -eq 0 ]
check "initial SP = 0x20018000 (top of SRAM1+SRAM2, __stack_top, 8-byte aligned)" $?

# 3. handlers
[ -n "$reset" ] && [ "$(vec 1)" -eq $((reset | 1)) ]; check "vector 1 = Reset_Handler | 1 (Thumb)" $?
bad=0
for i in $(seq 1 117); do
    v=$(vec "$i")
    case $i in
        7|8|9|10|13) [ "$v" -eq 0 ] || bad=1 ;;               # reserved core slots
        $((16 + 85))) [ "$v" -eq 0 ] || [ $((v & 1)) -eq 1 ] || bad=1 ;;  # reserved IRQ 85
        *) [ $((v & 1)) -eq 1 ] || bad=1 ;;
    esac
done
[ "$bad" -eq 0 ]; check "all used vectors have the Thumb bit, reserved ones are 0" $?
adc=$(symbol ADC1_2_IRQHandler)
tim2=$(symbol TIM2_IRQHandler)
[ -n "$adc" ] && [ "$(vec $((16 + 18)))" -eq $((adc | 1)) ] &&
    [ -n "$tim2" ] && [ "$(vec $((16 + 28)))" -eq $((tim2 | 1)) ]
check "IRQ 18 = ADC1_2_IRQHandler, IRQ 28 = TIM2_IRQHandler" $?

# 4. no VFP instruction before the CPACR write
disasm=$("$objdump" -d --no-show-raw-insn --disassemble=Reset_Handler "$elf" |
         awk '/^ +[0-9a-f]+:/ { $1 = ""; print }')
before_store=$(echo "$disasm" | awk '/^ *str/ { exit } { print }')
echo "$disasm" | grep -q '^ *str' && ! echo "$before_store" | grep -Eq '^ *v[a-z]'
check "no VFP instruction in Reset_Handler before the CPACR store" $?
echo "$disasm" | grep -q '^ *movw.*0xed88' && echo "$disasm" | grep -q '^ *movt.*0xe000' &&
    echo "$disasm" | awk '/^ *str/ { s = 1 } /^ *dsb/ && s { d = 1 } /^ *isb/ && d { i = 1 }
                          /^ *b(\.w)? / && i { ok = 1 } END { exit !ok }'
check "Reset_Handler: CPACR (0xE000ED88) store, DSB, ISB, then the branch to C" $?

# 5. no heap, no stdio
! "$nm" "$elf" | awk '{ print $NF }' | grep -Eqx '_?(malloc|free|_malloc_r|_sbrk|_sbrk_r|printf|_printf_float)'
check "no malloc/free/_sbrk/printf linked (no heap)" $?

# 6. no double-precision arithmetic on the flight path (the M4F FPU is single precision: every
#    double operation would be a soft-float library call)
dbl=$("$nm" "$elf" | awk '{ print $NF }' |
      grep -Ex '__aeabi_(d[a-z0-9]*|[fiul]2d|l2d|ul2d)|__(add|sub|mul|div)df3|__(extendsf|truncdf)[a-z0-9]*|__fix[a-z]*df[a-z]*|__float[a-z]*df|_?l?l?round|_?lrint|_?llrint' |
      tr '\n' ' ')
[ -z "$dbl" ]
check "no double-precision helper or llround/lround linked (nm)${dbl:+: $dbl}" $?

# 7. host-port settings stay on the host: no SocketCAN interface name in the image
! LC_ALL=C strings -a "$elf" | grep -q 'vcan'
check "no \"vcan\" string in the image (Linux port settings belong to hal/linux)" $?

echo "stm32g4-check: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
