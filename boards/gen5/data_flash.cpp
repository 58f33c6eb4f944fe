#include "data_flash.hpp"

#include "fpga_registers.hpp"

namespace rd::gen5 {

template class FcuDataFlash<MmioBus>;

void MmioBus::delay_us(std::uint32_t us) {
    const std::uint32_t start = fpga::reg(fpga::kTimerUs);
    // More than us ticks: the first may come at once.
    while (fpga::reg(fpga::kTimerUs) - start <= us) {}
}

}  // namespace rd::gen5
