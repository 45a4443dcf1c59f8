#pragma once
// Moving particles between the processes of a domain decomposition, one per-particle field at a
// time (every process calls with the same fields in the same order: these are collective). The
// particles of a process are [owned fluid | ghost fluid | owned walls | ghost walls]
// (particles/ParticleSet.hpp); the classes here know only these counts, not the fields.
//
//   Migration  at the start of a step, without ghosts: the owned particles that left this
//              process's box go to the process whose box holds them. The new order is
//              [kept fluid | arrived fluid | kept walls | arrived walls], arrivals by source rank.
//   Halo       then the ghosts: each owned particle within the halo of another process's box is
//              copied there (and, along periodic axes, its images, to any process, itself
//              included). add() makes the ghost slots; forward() refreshes them from the owners
//              (after an update of the owned particles within the step); strip() drops them.
//              The caller moves the images to their place after each forward of the positions.
// Every pair sum is then a gather over the owned particles: no process ever sums into a ghost.
#include "parallel/Communicator.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace marea {

namespace detail {

// values[index[k]] for each k, as bytes. T holds plain numbers (a number, a fixed-size Eigen vector,
// an array of numbers), which Eigen does not declare trivially copyable.
template <class T>
std::vector<std::byte> packed(const std::vector<T>& values, const std::vector<std::uint32_t>& index)
{
    std::vector<std::byte> bytes(index.size() * sizeof(T));
    for (std::size_t k = 0; k < index.size(); ++k)
        std::memcpy(bytes.data() + k * sizeof(T), &values[index[k]], sizeof(T));
    return bytes;
}

template <class T>
std::vector<std::size_t> bytesOf(const std::vector<std::size_t>& items)
{
    std::vector<std::size_t> out(items.size());
    for (std::size_t r = 0; r < items.size(); ++r) out[r] = items[r] * sizeof(T);
    return out;
}

// Received items, in rank order, as T.
template <class T>
std::vector<T> exchanged(const Communicator& comm, const std::vector<std::byte>& send,
                         const std::vector<std::size_t>& sendItems, const std::vector<std::size_t>& receiveItems)
{
    std::size_t total = 0;
    for (const std::size_t n : receiveItems) total += n;
    std::vector<T> out(total);
    comm.exchange(send.data(), bytesOf<T>(sendItems), reinterpret_cast<std::byte*>(out.data()),
                  bytesOf<T>(receiveItems));
    return out;
}

} // namespace detail

class Migration {
public:
    // destination[i]: the rank that owns particle i from now on, for the ownedFluid fluid
    // particles and then the walls of a layout without ghosts.
    void plan(const Communicator& comm, const std::vector<int>& destination, std::size_t ownedFluid)
    {
        const std::size_t ranks = static_cast<std::size_t>(comm.size());
        const int me = comm.rank();
        std::vector<std::vector<std::uint32_t>> fluidTo(ranks), wallsTo(ranks);
        keep_.clear();
        keptFluid_ = 0;
        for (std::size_t i = 0; i < destination.size(); ++i) {
            const bool fluid = i < ownedFluid;
            if (destination[i] == me) {
                keep_.push_back(static_cast<std::uint32_t>(i));
                keptFluid_ += fluid;
            } else {
                (fluid ? fluidTo : wallsTo)[static_cast<std::size_t>(destination[i])].push_back(
                    static_cast<std::uint32_t>(i));
            }
        }
        std::vector<std::size_t> sendFluid(ranks), sendWalls(ranks);
        send_.clear();
        sendItems_.assign(ranks, 0);
        for (std::size_t r = 0; r < ranks; ++r) {
            sendFluid[r] = fluidTo[r].size();
            sendWalls[r] = wallsTo[r].size();
            send_.insert(send_.end(), fluidTo[r].begin(), fluidTo[r].end());
            send_.insert(send_.end(), wallsTo[r].begin(), wallsTo[r].end());
            sendItems_[r] = sendFluid[r] + sendWalls[r];
        }
        receiveFluid_ = comm.exchangeCounts(sendFluid);
        receiveWalls_ = comm.exchangeCounts(sendWalls);
        receiveItems_.assign(ranks, 0);
        arrivedFluid_ = 0;
        arrived_ = 0;
        for (std::size_t r = 0; r < ranks; ++r) {
            receiveItems_[r] = receiveFluid_[r] + receiveWalls_[r];
            arrivedFluid_ += receiveFluid_[r];
            arrived_ += receiveItems_[r];
        }
        sent_ = send_.size();
    }

    std::size_t fluidCount() const { return keptFluid_ + arrivedFluid_; }
    std::size_t size() const { return keep_.size() + arrived_; }
    std::size_t sent() const { return sent_; }

    // One field of the layout the plan was made for, in the new layout.
    template <class T>
    void apply(const Communicator& comm, std::vector<T>& values) const
    {
        const std::vector<T> arrived =
            detail::exchanged<T>(comm, detail::packed(values, send_), sendItems_, receiveItems_);
        std::vector<T> out;
        out.reserve(size());
        for (std::size_t k = 0; k < keptFluid_; ++k) out.push_back(values[keep_[k]]);
        std::size_t at = 0;
        for (std::size_t r = 0; r < receiveItems_.size(); ++r) {
            out.insert(out.end(), arrived.begin() + static_cast<std::ptrdiff_t>(at),
                       arrived.begin() + static_cast<std::ptrdiff_t>(at + receiveFluid_[r]));
            at += receiveItems_[r];
        }
        for (std::size_t k = keptFluid_; k < keep_.size(); ++k) out.push_back(values[keep_[k]]);
        at = 0;
        for (std::size_t r = 0; r < receiveItems_.size(); ++r) {
            at += receiveFluid_[r];
            out.insert(out.end(), arrived.begin() + static_cast<std::ptrdiff_t>(at),
                       arrived.begin() + static_cast<std::ptrdiff_t>(at + receiveWalls_[r]));
            at += receiveWalls_[r];
        }
        values = std::move(out);
    }

private:
    std::vector<std::uint32_t> keep_, send_;
    std::size_t keptFluid_ = 0, arrivedFluid_ = 0, arrived_ = 0, sent_ = 0;
    std::vector<std::size_t> sendItems_, receiveItems_, receiveFluid_, receiveWalls_;
};

class Halo {
public:
    // One ghost to send: the owned particle's index in the layout without ghosts, and which
    // periodic image of it (imageCode: 0 the particle itself; see PeriodicImage in time/).
    struct Send {
        std::uint32_t index;
        std::uint8_t image;
    };

    // The ghosts of a layout without ghosts (ownedFluid fluid particles, then the walls up to
    // owned): fluidTo[r] and wallsTo[r] go to process r.
    void plan(const Communicator& comm, const std::vector<std::vector<Send>>& fluidTo,
              const std::vector<std::vector<Send>>& wallsTo, std::size_t ownedFluid, std::size_t owned)
    {
        const std::size_t ranks = static_cast<std::size_t>(comm.size());
        std::vector<std::size_t> sendFluid(ranks), sendWalls(ranks);
        std::vector<std::uint8_t> images;
        sendBefore_.clear();
        sendItems_.assign(ranks, 0);
        for (std::size_t r = 0; r < ranks; ++r) {
            sendFluid[r] = fluidTo[r].size();
            sendWalls[r] = wallsTo[r].size();
            for (const auto* list : {&fluidTo[r], &wallsTo[r]})
                for (const Send& item : *list) {
                    sendBefore_.push_back(item.index);
                    images.push_back(item.image);
                }
            sendItems_[r] = sendFluid[r] + sendWalls[r];
        }
        receiveFluid_ = comm.exchangeCounts(sendFluid);
        receiveWalls_ = comm.exchangeCounts(sendWalls);
        ownedFluid_ = ownedFluid;
        ownedWalls_ = owned - ownedFluid;
        ghostFluid_ = ghostWalls_ = 0;
        receiveItems_.assign(ranks, 0);
        for (std::size_t r = 0; r < ranks; ++r) {
            ghostFluid_ += receiveFluid_[r];
            ghostWalls_ += receiveWalls_[r];
            receiveItems_[r] = receiveFluid_[r] + receiveWalls_[r];
        }
        // The same particles in the layout with ghosts (the owned walls sit after the ghost fluid),
        // and the slot of each ghost as it arrives.
        sendAfter_ = sendBefore_;
        for (auto& i : sendAfter_)
            if (i >= ownedFluid_) i += static_cast<std::uint32_t>(ghostFluid_);
        slots_.clear();
        std::size_t fluidSlot = ownedFluid_, wallSlot = ownedFluid_ + ghostFluid_ + ownedWalls_;
        for (std::size_t r = 0; r < ranks; ++r) {
            for (std::size_t k = 0; k < receiveFluid_[r]; ++k)
                slots_.push_back(static_cast<std::uint32_t>(fluidSlot++));
            for (std::size_t k = 0; k < receiveWalls_[r]; ++k) slots_.push_back(static_cast<std::uint32_t>(wallSlot++));
        }
        std::vector<std::uint8_t> arrived = detail::exchanged<std::uint8_t>(
            comm,
            std::vector<std::byte>(reinterpret_cast<const std::byte*>(images.data()),
                                   reinterpret_cast<const std::byte*>(images.data() + images.size())),
            sendItems_, receiveItems_);
        images_.clear();
        arrivals_.clear();
        const std::size_t me = static_cast<std::size_t>(comm.rank());
        std::size_t k = 0;
        for (std::size_t r = 0; r < ranks; ++r)
            for (std::size_t n = 0; n < receiveItems_[r]; ++n, ++k) {
                const Image ghost{slots_[k], arrived[k], r == me};
                arrivals_.push_back(ghost);
                if (ghost.image != 0) images_.push_back(ghost);
            }
    }

    // A ghost: its slot, which periodic image of its owner's particle it is (imageCode: 0 the
    // particle itself), and whether its owner is this process (an image of its own particle).
    struct Image {
        std::uint32_t slot;
        std::uint8_t image;
        bool self;
    };
    // The ghosts that are periodic images.
    const std::vector<Image>& images() const { return images_; }
    // Every ghost.
    const std::vector<Image>& arrivals() const { return arrivals_; }

    std::size_t ghostFluid() const { return ghostFluid_; }
    std::size_t ghostWalls() const { return ghostWalls_; }
    std::size_t ghosts() const { return ghostFluid_ + ghostWalls_; }

    // A field of the layout without ghosts, given its ghost slots filled from the owners.
    template <class T>
    void add(const Communicator& comm, std::vector<T>& values) const
    {
        values.insert(values.begin() + static_cast<std::ptrdiff_t>(ownedFluid_), ghostFluid_, T{});
        values.resize(values.size() + ghostWalls_, T{});
        forward(comm, values);
    }

    // The ghosts of a field with ghosts, refreshed from their owners.
    template <class T>
    void forward(const Communicator& comm, std::vector<T>& values) const
    {
        const std::vector<T> arrived =
            detail::exchanged<T>(comm, detail::packed(values, sendAfter_), sendItems_, receiveItems_);
        for (std::size_t k = 0; k < arrived.size(); ++k) values[slots_[k]] = arrived[k];
    }

    // A field with ghosts, without them.
    template <class T>
    void strip(std::vector<T>& values) const
    {
        values.resize(values.size() - ghostWalls_);
        values.erase(values.begin() + static_cast<std::ptrdiff_t>(ownedFluid_),
                     values.begin() + static_cast<std::ptrdiff_t>(ownedFluid_ + ghostFluid_));
    }

private:
    std::vector<std::uint32_t> sendBefore_, sendAfter_, slots_;
    std::vector<Image> images_, arrivals_;
    std::vector<std::size_t> sendItems_, receiveItems_, receiveFluid_, receiveWalls_;
    std::size_t ownedFluid_ = 0, ownedWalls_ = 0, ghostFluid_ = 0, ghostWalls_ = 0;
};

} // namespace marea
