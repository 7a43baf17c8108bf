#include <throwkit/planners/max_speed.hpp>

#include <throwkit/robots/errors.hpp>

#include <cmath>

namespace throwkit::planners
{

const char* toString(ThrowMode mode)
{
    switch (mode)
    {
    case ThrowMode::Arm: return "arm";
    case ThrowMode::WaistArm: return "waist_arm";
    case ThrowMode::WholeBody: return "whole_body";
    }
    return "?";
}

std::string bindingLimitFromMessage(const std::string& m)
{
    const std::string key = "best found: peak ";
    const size_t a = m.find(key);
    if (a != std::string::npos)
    {
        const size_t b = m.find(" at ", a + key.size());
        const size_t c = m.find(" x its limit", a);
        std::string out = m.substr(a + key.size(), b == std::string::npos ? std::string::npos : b - a - key.size());
        if (b != std::string::npos && c != std::string::npos && out.rfind("balance", 0) != 0)
            out += " (" + m.substr(b + 4, c - b - 4) + " x its limit at the best line found)";
        return out;
    }
    const std::string wb = " m/s: ";
    const size_t w = m.rfind(wb);
    if ((m.rfind("whole-body throw at ", 0) == 0 || m.rfind("throw at ", 0) == 0) && w != std::string::npos)
        return m.substr(w + wb.size());
    return m;
}

MaxSpeedResult searchMaxSpeed(const std::function<void(double)>& plan, const MaxSpeedOptions& o)
{
    MaxSpeedResult r;
    auto attempt = [&](double s) {
        try
        {
            plan(s);
            r.tried.emplace_back(s, true);
            return true;
        }
        catch (const InfeasibleError& e)
        {
            r.tried.emplace_back(s, false);
            if (r.failedSpeed == 0.0 || s < r.failedSpeed)
            {
                r.failedSpeed = s;
                r.bindingLimit = bindingLimitFromMessage(e.what());
            }
            return false;
        }
    };
    double lo = 0.0, hi = 0.0;  // lo: planned, hi: failed (0 = unknown)
    double s = std::min(o.start, o.ceiling);
    if (attempt(s))
    {
        lo = s;
        while (hi == 0.0 && lo < o.ceiling)
        {
            s = std::min(o.ceiling, lo * 1.3);
            if (attempt(s))
                lo = s;
            else
                hi = s;
        }
    }
    else
    {
        hi = s;
        while (lo == 0.0 && hi > o.floor)
        {
            s = hi / 1.5;
            if (attempt(s))
                lo = s;
            else
                hi = s;
        }
    }
    if (lo == 0.0)
        return r;  // nothing planned above the floor
    while (hi > 0.0 && hi - lo > o.resolution)
    {
        s = 0.5 * (lo + hi);
        if (attempt(s))
            lo = s;
        else
            hi = s;
    }
    r.speed = lo;
    return r;
}

}  // namespace throwkit::planners
