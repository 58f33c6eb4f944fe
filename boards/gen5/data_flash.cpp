#include "data_flash.hpp"

namespace rd::gen5 {

template class FcuDataFlash<MmioBus>;
template class FcuRomFlash<MmioBus>;

}  // namespace rd::gen5
