// The encoder's memory estimate (image.max_memory_mb): the documented formula by hand,
// against peak RSS measured with /usr/bin/time -f %M on tiled Middlebury Bowling1 frames
// (docs/reliability.md, "Memory"), and the refusal before any work.
#include <gtest/gtest.h>

#include <string>

#include "srs/error.hpp"
#include "srs/scene/encoding_memory.hpp"
#include "srs/scene/scene_encoder.hpp"

namespace {

srs::Parameters withThreads(int threads, int workingLongSide = 0) {
    srs::Parameters p;
    p.features.threads = threads;
    p.features.workingLongSide = workingLongSide;
    return p;
}

constexpr std::int64_t kMiB = 1024 * 1024;

}  // namespace

TEST(EncodingMemory, TheFormulaByHand) {
    // a 1000x1000 pair, one worker: 100 MiB + 24 B x 2e6 decoded + 250 B x 1e6 working
    EXPECT_EQ(srs::estimateEncodingMemory({1000, 1000}, true, withThreads(1)).bytes,
              100 * kMiB + 48'000'000 + 250'000'000);
    // at a working long side of 500 the stages see 500x500 pixels; decoding still 2e6
    const auto half = srs::estimateEncodingMemory({1000, 1000}, true, withThreads(1, 500));
    EXPECT_EQ(half.workingSize, cv::Size(500, 500));
    EXPECT_EQ(half.bytes, 100 * kMiB + 48'000'000 + 250 * 250'000);
    // a single frame, two workers: 25 B per working pixel each
    EXPECT_EQ(srs::estimateEncodingMemory({1000, 1000}, false, withThreads(2)).bytes,
              100 * kMiB + 24'000'000 + 2 * 25'000'000);
    // more workers than tasks that run at once (3 channels x 2 frames) count as 6
    EXPECT_EQ(srs::estimateEncodingMemory({1000, 1000}, true, withThreads(64)).workers, 6);
}

// Peak RSS of `srs encode` (KB, /usr/bin/time -f %M) on Bowling1's view1/view5 tiled k x k
// (417x370 each), this 2-core VM. The estimate must cover each one, and not by more than
// half again, or the cap would refuse what fits.
TEST(EncodingMemory, CoversWhatWasMeasured) {
    struct Measured {
        int k;
        bool pair;
        int threads;
        int workingLongSide;
        std::int64_t rssKb;
    };
    const Measured runs[] = {
        {2, true, 2, 0, 406'628},    {3, true, 2, 0, 793'180},  {5, true, 2, 0, 2'004'988},
        {8, true, 2, 0, 5'016'124},  {3, true, 1, 0, 473'480},  {5, true, 1, 0, 1'137'404},
        {5, false, 2, 0, 366'132},   {8, false, 2, 0, 758'088}, {8, true, 2, 640, 529'180},
        {5, false, 2, 640, 181'092},
    };
    for (const auto& r : runs) {
        const cv::Size frame(417 * r.k, 370 * r.k);
        const auto e =
            srs::estimateEncodingMemory(frame, r.pair, withThreads(r.threads, r.workingLongSide));
        const double measured = static_cast<double>(r.rssKb) * 1024.0;
        SCOPED_TRACE(std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                     (r.pair ? " pair" : " single") + ", " + std::to_string(r.threads) +
                     " threads, working long side " + std::to_string(r.workingLongSide));
        EXPECT_GE(static_cast<double>(e.bytes), measured);
        EXPECT_LE(static_cast<double>(e.bytes), 1.5 * measured);
    }
}

TEST(EncodingMemory, ALargePairIsRefusedBeforeAnyWorkNamingItsFramesAndTheWayOut) {
    srs::SceneCapture capture;
    capture.f1 = cv::Mat(3000, 4000, CV_8UC3, cv::Scalar(90, 120, 150));
    capture.f2 = capture.f1.clone();
    capture.f1Path = "left.png";
    capture.f2Path = "right.png";
    srs::Parameters p = withThreads(1);
    p.image.maxMemoryMb = 1024;  // the estimate is 3.4 GiB
    try {
        (void)srs::encodeScene(capture, p);
        FAIL() << "a pair estimated at 3.4 GiB was encoded under a 1 GB cap";
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::BadInput);
        const std::string m = e.what();
        for (const char* part : {"left.png", "right.png", "4000x3000", "3.4 GiB",
                                 "image.max_memory_mb = 1024", "features.working_long_side"})
            EXPECT_NE(m.find(part), std::string::npos) << part << " not in: " << m;
    }
    // at the real-photo profile's 640 px the same pair fits: 100 MiB + 576 MB + 250 x 640 x 480
    p.features.workingLongSide = 640;
    EXPECT_NO_THROW(srs::requireEncodingMemory(capture.f1.size(), true, p, "left.png"));
}
