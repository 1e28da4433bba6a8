// Copyright 2026 The OMU Authors
// SPDX-License-Identifier: Apache-2.0
//
// The readers of omu/io/readers.h as PCL point clouds, for callers that use PCL themselves
// (they link PCL's pcl_common). Each scan is a pcl::PointCloud<pcl::PointXYZ> in the world
// frame whose sensor_origin_ holds the sensor origin (sensor_orientation_ is the identity:
// the points are already rotated). omu-sim itself uses the PCL-free omu::PointScan.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include <string>
#include <vector>

#include "omu/io/readers.h"

namespace omu {

pcl::PointCloud<pcl::PointXYZ> to_pcl(const PointScan& scan);
PointScan from_pcl(const pcl::PointCloud<pcl::PointXYZ>& cloud, const std::string& source = "pcl");

// read_scans() as PCL clouds.
std::vector<pcl::PointCloud<pcl::PointXYZ>> read_scans_pcl(const std::string& path, const ScanRange& range = {});

}  // namespace omu
