#include <gtest/gtest.h>
#include <opencv2/features2d.hpp>
#include <opencv2/imgcodecs.hpp>
TEST(TmpSift, Iguazu) {
    const std::string d = SRS_SHARED_DATA "/repeatability/iguazu/";
    const cv::Mat a = cv::imread(d + "img1.pgm", cv::IMREAD_GRAYSCALE), b = cv::imread(d + "img2.pgm", cv::IMREAD_GRAYSCALE);
    std::vector<cv::KeyPoint> ka, kb;
    cv::SIFT::create()->detect(a, ka);
    cv::SIFT::create()->detect(b, kb);
    std::vector<float> sizes; for (auto& k : ka) sizes.push_back(k.size);
    std::sort(sizes.begin(), sizes.end());
    int near1 = 0, near1s = 0;
    for (auto& k : ka) {
        bool f = false, fs = false;
        for (auto& q : kb) { double dd = cv::norm(k.pt - q.pt); if (dd < 1.5) { f = true; if (std::abs(q.size / k.size - 1) < 0.2) fs = true; } }
        near1 += f; near1s += fs;
    }
    std::cout << "sizes p10 p50 p90 " << sizes[sizes.size()/10] << " " << sizes[sizes.size()/2] << " " << sizes[sizes.size()*9/10] << " n " << ka.size() << " within1.5px " << near1 << " +size20% " << near1s << "\n";
}
