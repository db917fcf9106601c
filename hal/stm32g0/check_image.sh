#!/usr/bin/env bash
# check_image.sh — static checks of the STM32G0B1RE image (Cortex-M0+, no FPU; it cannot be run
# here: no board, no QEMU model). Usage: check_image.sh <elf> [<toolchain prefix>]
#   1. the ELF entry point is Reset_Handler; .isr_vector sits at 0x08000000, 192 bytes
#      (16 core + 32 STM32G0B1 vectors);
#   2. word 0 (initial MSP) = 0x20024000 = top of the 144 KB SRAM = __stack_top, 8-byte aligned;
#   3. word 1 = Reset_Handler with the Thumb bit; every used vector is odd (Thumb), the reserved
#      core slots are 0; IRQ 21/22 (TIM16_FDCAN_IT0/TIM17_FDCAN_IT1) are set;
#   4. no floating point: no soft-float helper (__aeabi_f*/__aeabi_d*, libgcc's *sf*/*df*
#      routines, conversions) and no libm function in the image (nm), no FPU instruction (objdump);
#   5. the q31 twin is linked (ConeattUpdate_q31) and no f32 twin entry point is;
#   6. no heap: none of malloc/free/_sbrk/printf is linked.
# Then prints the image size (text/data/bss) and the q31 library's share of the text.
# Prints one line per check and "stm32g0-check: N passed, N failed"; exit status 1 on a failure.
set -u
elf=${1:?usage: check_image.sh <elf> [prefix]}
prefix=${2:-arm-none-eabi-}
nm="${prefix}nm"
objdump="${prefix}objdump"
readelf="${prefix}readelf"
size="${prefix}size"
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

if [ ! -f "$elf" ]; then
    echo "check_image.sh: no such image: $elf" >&2
    exit 1
fi

mapfile -t words < <("$objdump" -s -j .isr_vector "$elf" | awk '
    /^ [0-9a-f]+ / { for (i = 2; i <= 5; ++i) if ($i ~ /^[0-9a-f]+$/ && length($i) == 8) {
        w = $i; print substr(w,7,2) substr(w,5,2) substr(w,3,2) substr(w,1,2) } }')
vec() { echo $((16#${words[$1]:-0})); }

# 1. entry point and vector table placement
entry=$("$readelf" -h "$elf" | awk '/Entry point address/ { print $4 }')
reset=$(symbol Reset_Handler)
[ -n "$reset" ] && [ $((entry)) -eq $((reset | 1)) ]; check "ELF entry point is Reset_Handler" $?
read -r addr vsize < <("$readelf" -SW "$elf" |
                       awk '{ for (i = 1; i < NF; ++i) if ($i == ".isr_vector") { print $(i + 2), $(i + 4); exit } }')
[ "$((16#${addr:-0}))" -eq $((0x08000000)) ]; check ".isr_vector at 0x08000000" $?
[ "$((16#${vsize:-0}))" -eq 192 ] && [ "${#words[@]}" -eq 48 ]
check ".isr_vector is 48 words (16 core + 32 STM32G0B1 vectors)" $?

# 2. initial stack pointer
sp=$(vec 0)
top=$(symbol __stack_top)
[ "$sp" -eq $((0x20024000)) ] && [ -n "$top" ] && [ "$sp" -eq "$top" ] && [ $((sp % 8)) -eq 0 ]
check "initial SP = 0x20024000 (top of the 144 KB SRAM, __stack_top, 8-byte aligned)" $?

# 3. handlers
[ -n "$reset" ] && [ "$(vec 1)" -eq $((reset | 1)) ]; check "vector 1 = Reset_Handler | 1 (Thumb)" $?
bad=0
for i in $(seq 1 47); do
    v=$(vec "$i")
    case $i in
        4|5|6|7|8|9|10|12|13) [ "$v" -eq 0 ] || bad=1 ;;   # reserved core slots (Armv6-M)
        *) [ $((v & 1)) -eq 1 ] || bad=1 ;;
    esac
done
[ "$bad" -eq 0 ]; check "all used vectors have the Thumb bit, reserved ones are 0" $?
[ $(($(vec $((16 + 21))) & 1)) -eq 1 ] && [ $(($(vec $((16 + 22))) & 1)) -eq 1 ]
check "IRQ 21/22 (TIM16_FDCAN_IT0, TIM17_FDCAN_IT1) have handlers" $?

# 4. no floating point at all
names=$("$nm" "$elf" | awk '{ print $NF }')
fp=$(echo "$names" |
     grep -Ex '__aeabi_(f[a-z0-9]*|d[a-z0-9]*|[iu]2[fd]|l2[fd]|ul2[fd]|cf[a-z0-9]*|cd[a-z0-9]*)|__[a-z0-9]*(sf|df)[0-9][a-z0-9]*|__(float|fix)[a-z0-9]*|(sin|cos|tan|asin|acos|atan|atan2|exp|log|log10|pow|sqrt|hypot|fabs|floor|ceil|round|lround|fmod|sincos)[fl]?' |
     tr '\n' ' ')
[ -z "$fp" ]; check "no soft-float helper or libm function linked (nm)${fp:+: $fp}" $?
! "$objdump" -d "$elf" | grep -Eq $'\tv(add|sub|mul|div|ldr|str|mov|mrs|msr|cvt|cmp|sqrt|push|pop)'
check "no FPU instruction in the image (objdump)" $?

# 5. the twin it runs
echo "$names" | grep -qx 'ConeattUpdate_q31' && ! echo "$names" | grep -Eqx 'ConeattUpdate(_f32)?'
check "ConeattUpdate_q31 linked, the float32 twin not" $?

# 6. no heap, no stdio
! echo "$names" | grep -Eqx '_?(malloc|free|_malloc_r|_sbrk|_sbrk_r|printf|_printf_float)'
check "no malloc/free/_sbrk/printf linked (no heap)" $?

read -r text data bss _ < <("$size" "$elf" | awk 'NR == 2')
q31=0
while read -r _ sz _ name; do
    case $name in
        Coneatt*_q31|Q31*|coneattSettingsDefault_q31|kSinQ30*|kRecipStart|kAtanBam*|CordicOctant|\
        FloorSqrt32|StageRates|NutationTrig*|RotateTrig|StageOffset|SampleRadial|\
        PhaseRateIntegrandLessX|Sum2Step|AngleAdd|StateValid|SampleValid|SettingsValid|SinQ30|\
        OneMinusCos|ClampTrig|RateInt32) q31=$((q31 + 16#$sz)) ;;
    esac
done < <("$nm" -S "$elf" | awk 'NF == 4')
echo "stm32g0 image: text $text B, data $data B, bss $bss B (flash $((text + data)) B); q31 library $q31 B of it"
echo "stm32g0-check: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
