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
    // the saliency stage at its 512x384 working size with 12 ROI passes: (140 + 4 x 12) B each
    constexpr std::int64_t saliency = 512 * 384 * (140 + 4 * 12);
    // a 1000x1000 pair, one worker: 100 MiB + 24 B x 2e6 decoded + 250 B x 1e6 working
    EXPECT_EQ(srs::estimateEncodingMemory({1000, 1000}, true, withThreads(1)).bytes,
              100 * kMiB + 48'000'000 + 250'000'000 + saliency);
    // at a working long side of 500 the stages see 500x500 pixels; decoding still 2e6
    const auto half = srs::estimateEncodingMemory({1000, 1000}, true, withThreads(1, 500));
    EXPECT_EQ(half.workingSize, cv::Size(500, 500));
    EXPECT_EQ(half.bytes, 100 * kMiB + 48'000'000 + 250 * 250'000 + saliency);
    // a single frame, two workers: 25 B per working pixel each
    EXPECT_EQ(srs::estimateEncodingMemory({1000, 1000}, false, withThreads(2)).bytes,
              100 * kMiB + 24'000'000 + 2 * 25'000'000 + saliency);
    // more workers than tasks that run at once (3 channels x 2 frames) count as 6
    EXPECT_EQ(srs::estimateEncodingMemory({1000, 1000}, true, withThreads(64)).workers, 6);
    // a 4096x4096 saliency working size with 1000 ROI passes: 16.8 M x 4140 B, at worst
    srs::Parameters big = withThreads(1);
    big.saliency.workingWidth = big.saliency.workingHeight = 4096;
    big.saliency.roiMaxIterations = 1000;
    EXPECT_EQ(srs::estimateEncodingMemory({512, 512}, false, big).bytes,
              100 * kMiB + 24 * 262'144 + 25 * 262'144 + std::int64_t{4096} * 4096 * 4140);
}

// Peak RSS of `srs encode` (KB, /usr/bin/time -f %M) on Bowling1's view1/view5 tiled k x k
// (417x370 each), and on baboon.jpg at larger saliency working sizes, this 2-core VM. The estimate
// must cover each one, and not by more than half again, or the cap would refuse what fits.
TEST(EncodingMemory, CoversWhatWasMeasured) {
    struct Measured {
        int k;
        bool pair;
        int threads;
        int workingLongSide;
        std::int64_t rssKb;
        int saliencySide = 0;  ///< 0: saliency's own 512x384
    };
    const Measured runs[] = {
        {2, true, 2, 0, 406'628},
        {3, true, 2, 0, 793'180},
        {5, true, 2, 0, 2'004'988},
        {8, true, 2, 0, 5'016'124},
        {3, true, 1, 0, 473'480},
        {5, true, 1, 0, 1'137'404},
        {5, false, 2, 0, 366'132},
        {8, false, 2, 0, 758'088},
        {8, true, 2, 640, 529'180},
        {5, false, 2, 640, 181'092},
        // baboon.jpg (512x512) with saliency at 2048x1536 and 4096x4096 (k = 0: not tiled)
        {0, false, 2, 0, 533'456, 2048},
        {0, false, 2, 0, 2'333'388, 4096},
    };
    for (const auto& r : runs) {
        const cv::Size frame = r.k > 0 ? cv::Size(417 * r.k, 370 * r.k) : cv::Size(512, 512);
        srs::Parameters p = withThreads(r.threads, r.workingLongSide);
        if (r.saliencySide > 0) {
            p.saliency.workingWidth = r.saliencySide;
            p.saliency.workingHeight = r.saliencySide == 2048 ? 1536 : 4096;
        }
        const auto e = srs::estimateEncodingMemory(frame, r.pair, p);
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
    p.image.maxMemoryMb = 1024;  // the estimate is 3.5 GiB
    try {
        (void)srs::encodeScene(capture, p);
        FAIL() << "a pair estimated at 3.5 GiB was encoded under a 1 GB cap";
    } catch (const srs::Error& e) {
        EXPECT_EQ(e.kind(), srs::ErrorKind::BadInput);
        const std::string m = e.what();
        for (const char* part : {"left.png", "right.png", "4000x3000", "3.5 GiB",
                                 "image.max_memory_mb = 1024", "features.working_long_side"})
            EXPECT_NE(m.find(part), std::string::npos) << part << " not in: " << m;
    }
    // saliency far above its 512x384 names saliency's parameters instead
    srs::Parameters big = withThreads(1);
    big.saliency.workingWidth = big.saliency.workingHeight = 4096;
    big.saliency.roiMaxIterations = 1000;
    try {
        srs::requireEncodingMemory({512, 512}, false, big, "baboon.jpg");
        FAIL() << "saliency at 4096x4096 with 1000 ROI passes fitted in 8 GiB";
    } catch (const srs::Error& e) {
        const std::string m = e.what();
        for (const char* part : {"baboon.jpg", "saliency at 4096x4096 with up to 1000 ROI passes",
                                 "saliency.working_width", "saliency.roi_max_iterations"})
            EXPECT_NE(m.find(part), std::string::npos) << part << " not in: " << m;
    }
    // at the real-photo profile's 640 px the same pair fits: 100 MiB + 576 MB + 250 x 640 x 480
    p.features.workingLongSide = 640;
    EXPECT_NO_THROW(srs::requireEncodingMemory(capture.f1.size(), true, p, "left.png"));
}
