// Taking what a reader holds in batches. Fast DDS 2.9 walks a reader's
// instances (one per wearer) from the first on every take, and over every
// reliable sample still waiting for a repair, so a take per sample costs the
// wearers per sample; a batch shares one walk (docs/benchmarks.md,
// "Recording throughput").
#pragma once

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include <cstddef>

namespace wns::dds {

/// Takes every sample the reader holds, a batch of at most the reader's
/// max_samples_per_read per take (loaned, returned after each batch), and
/// calls on_sample(sample, info) for each one with valid data (the sample a
/// loaned T&, whose contents on_sample may move out). Stops after a
/// batch shorter than that limit, without another walk to learn there is
/// nothing more, or when `more()` says no (checked before each take).
/// Returns the samples taken.
template <typename T, typename OnSample, typename More>
std::size_t take_batches(eprosima::fastdds::dds::DataReader& reader, OnSample&& on_sample, More&& more) {
  namespace fdds = eprosima::fastdds::dds;
  const std::int32_t limit = reader.get_qos().reader_resource_limits().max_samples_per_read;
  std::size_t taken = 0;
  fdds::LoanableSequence<T> samples;
  fdds::SampleInfoSeq infos;
  for (bool full = true; full && more();) {
    if (reader.take(samples, infos, limit) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) break;
    const auto n = samples.length();
    for (fdds::LoanableCollection::size_type i = 0; i < n; ++i) {
      if (infos[i].valid_data) on_sample(samples[i], infos[i]);
    }
    reader.return_loan(samples, infos);
    taken += static_cast<std::size_t>(n);
    full = static_cast<std::int32_t>(n) >= limit;
  }
  return taken;
}

/// take_batches until the reader holds nothing.
template <typename T, typename OnSample>
std::size_t take_batches(eprosima::fastdds::dds::DataReader& reader, OnSample&& on_sample) {
  return take_batches<T>(reader, on_sample, [] { return true; });
}

}  // namespace wns::dds
