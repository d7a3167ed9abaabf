// The parameter table of link signing (SigningConfig), the one description of a
// `signing:` section that the firmware's and the gateway's tables both use.
#include "core/common/params.hpp"
#include "core/link/message_signing.hpp"

namespace pasillo {
namespace core {
namespace link {

namespace {

const ParamEntry kSigningEntries[] = {
    param(PASILLO_PARAM_SLOT(SigningConfig, enabled), "", unranged(),
          "sign every message sent; act only on the other end's authentic, fresh ones"),
    param_text("key_file",
               "host: per-vehicle key, 64 hex digits (head -c 32 /dev/urandom | xxd -p -c 64), "
               "chmod 600, relative to the config file",
               "required when enabled (--link-key wins)"),
    param(PASILLO_PARAM_SLOT(SigningConfig, link_id), "", counts(0u, 255u),
          "link id this end signs with (gateway 0, firmware 1)"),
    param(PASILLO_PARAM_SLOT(SigningConfig, peer_link_id), "", counts(0u, 255u),
          "the other end's link id, the only one accepted"),
};

}  // namespace

const ParamTable kSigningParams = {"SigningConfig", kSigningEntries,
                                   sizeof kSigningEntries / sizeof kSigningEntries[0], nullptr};

}  // namespace link
}  // namespace core
}  // namespace pasillo
